//! Every stage's image, and every scene of stage 10, locked.
//!
//! On the reference adapter (lavapipe through Vulkan) rendering is bit-exact, so the PNG is
//! compared byte for byte with the insta snapshot in `snapshots/` (review changes with
//! `cargo insta review`). On any other adapter the render is compared with the committed image
//! under a FLIP tolerance, and the actual and difference images are written to `target/`.

mod common;

use common::{RAY_STAGES, gpu, pink_pixels, pixels_off, snapshot_image, snapshot_name, stages};
use raystages::tolerance::{Adapter, tolerance};
use raystages::{Gpu, Method, RenderOptions, Stage, Tracer};

/// The renders locked with `--method robust` too, as (stage, scene): the shadows, and the ray
/// tree, whose origins come from the robust offsets. Named `stage4-robust` and so on.
const ROBUST: [(&str, &str); 2] = [("stage4", "lecture"), ("stage10", "combined")];

/// The stages and scenes of [`ROBUST`], with their snapshot names.
fn robust_renders() -> impl Iterator<Item = (&'static Stage, &'static str, String)> {
    ROBUST.iter().map(|&(stage, scene)| {
        let stage = stages::by_name(stage).expect("a stage of the list");
        let choice = stage.scene(scene).expect("a scene of the stage");
        (
            stage,
            choice.name,
            format!("{}-robust", snapshot_name(stage, choice.name)),
        )
    })
}

fn check(stage: &Stage, scene: &str, name: &str, method: Method) {
    check_on(gpu(), stage, scene, name, method);
}

fn check_on(gpu: &Gpu, stage: &Stage, scene: &str, name: &str, method: Method) {
    let choice = stage.scene(scene).expect("the stage has the scene");
    let (built, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    let options = RenderOptions {
        max_depth: choice.depth,
        method,
        ..RenderOptions::default()
    };
    // With the pink clear, which the shipped main.wgsl skips, so that a pixel left out shows.
    let rendered = Tracer::with_tuning(gpu, stage.modules, built, &layers, common::clearing())
        .and_then(|mut t| t.render(gpu, &options))
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(
        pink_pixels(&rendered.image),
        0,
        "{name}: some pixels were never written"
    );
    let png = raystages::png::encode(&rendered.image);
    if gpu.is_reference() {
        insta::with_settings!({
            snapshot_path => "../snapshots",
            prepend_module_to_snapshot => false,
            omit_expression => true,
            description => format!("{} ({}), scene {scene}, method {}, 512x512 on {}", stage.name, stage.title, method.name(), gpu.describe()),
        }, {
            insta::assert_binary_snapshot!(&format!("{name}.png"), png);
        });
        return;
    }
    // The table the binaries' check reads; the FLIP bound is the tests' own column.
    let tolerance = tolerance(Adapter::of(gpu), name)
        .unwrap_or_else(|| panic!("no tolerance measured for {name} on {}", gpu.describe()));
    let expected = snapshot_image(name);
    let d = raystages_lab::compare::compare(&expected, &rendered.image);
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/snapshot-diffs");
    std::fs::create_dir_all(&out).expect("target/ is writable");
    raystages::png::save(&rendered.image, &out.join(format!("{name}-actual.png"))).expect("write actual");
    raystages::png::save(&d.error_map, &out.join(format!("{name}-diff.png"))).expect("write diff");
    let off = pixels_off(&expected, &rendered.image);
    println!(
        "{name} on {}: FLIP mean {:.6}, {off} pixels more than 10% off, max channel difference {}",
        gpu.describe(),
        d.flip_mean,
        d.max_channel
    );
    assert!(
        d.flip_mean <= tolerance.flip && off <= tolerance.pixels && d.max_channel <= tolerance.channel,
        "{name} on {}: FLIP mean {}, {off} pixels off, channel {} against {tolerance:?}; see {}",
        gpu.describe(),
        d.flip_mean,
        d.max_channel,
        out.display()
    );
}

/// Every scene of every stage in the list, and the robust renders of [`ROBUST`], and nothing
/// else, has a locked image.
#[test]
fn every_scene_matches_its_snapshot() {
    let mut expected = vec!["stage1.snap".to_string()];
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            let name = snapshot_name(stage, choice.name);
            check(stage, choice.name, &name, Method::Lecture);
            expected.extend([format!("{name}.snap"), format!("{name}.snap.png")]);
        }
    }
    for (stage, scene, name) in robust_renders() {
        check(stage, scene, &name, Method::Robust);
        expected.extend([format!("{name}.snap"), format!("{name}.snap.png")]);
    }
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("snapshots");
    let mut committed: Vec<String> = std::fs::read_dir(&folder)
        .expect("snapshots/")
        .map(|f| f.expect("an entry").file_name().to_string_lossy().into_owned())
        .filter(|f| f.ends_with(".snap") || f.ends_with(".snap.png"))
        .collect();
    committed.sort();
    expected.sort();
    assert_eq!(committed, expected, "snapshots/ against the stage list");
}

/// Every scene on wgpu's OpenGL backend as well, where the machine has it (llvmpipe GL here): a
/// machine without a Vulkan driver falls back to it. In CI it must be there.
#[test]
fn every_scene_on_opengl_is_within_its_tolerance() {
    if Adapter::of(gpu()) == Adapter::LlvmpipeGl {
        // The default adapter is that backend already: the test above held it to these
        // tolerances.
        return;
    }
    let gl = match Gpu::headless_on(wgpu::Backends::GL) {
        Ok(gl) if Adapter::of(&gl) == Adapter::LlvmpipeGl => gl,
        found => {
            let what = found.map_or_else(|e| e.to_string(), |g| g.describe());
            assert!(
                std::env::var_os("CI").is_none(),
                "CI must have llvmpipe's OpenGL, found {what}"
            );
            common::note_once(&format!("the OpenGL snapshot test is skipped: no llvmpipe GL ({what})"));
            return;
        }
    };
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            check_on(
                &gl,
                stage,
                choice.name,
                &snapshot_name(stage, choice.name),
                Method::Lecture,
            );
        }
    }
    for (stage, scene, name) in robust_renders() {
        check_on(&gl, stage, scene, &name, Method::Robust);
    }
}
