//! Every stage's image, and every scene of stage 10, locked.
//!
//! On the reference adapter (lavapipe through Vulkan) rendering is bit-exact, so the PNG is
//! compared byte for byte with the insta snapshot in `snapshots/` (review changes with
//! `cargo insta review`). On any other adapter the render is compared with the committed image
//! under a FLIP tolerance, and the actual and difference images are written to `target/`.

mod common;

use common::{RAY_STAGES, gpu, pink_pixels, render};
use raystages::Stage;

/// The mean FLIP error allowed on adapters other than lavapipe. Not yet measured on a GPU:
/// a first guess, to be set from the first real-GPU run (wgpu's own examples use 0.01-0.05).
const FLIP_TOLERANCE: f32 = 0.02;

fn check(stage: &Stage, scene: &str, name: &str) {
    let rendered = render(stage, scene, 512, 512);
    assert_eq!(
        pink_pixels(&rendered.image),
        0,
        "{name}: some pixels were never written"
    );
    let png = raystages::png::encode(&rendered.image);
    let gpu = gpu();
    if gpu.is_reference() {
        insta::with_settings!({
            snapshot_path => "../snapshots",
            prepend_module_to_snapshot => false,
            omit_expression => true,
            description => format!("{} ({}), scene {scene}, 512x512 on {}", stage.name, stage.title, gpu.describe()),
        }, {
            insta::assert_binary_snapshot!(&format!("{name}.png"), png);
        });
        return;
    }
    let committed = format!("{}/snapshots/{name}.snap.png", env!("CARGO_MANIFEST_DIR"));
    let expected = image::open(&committed)
        .unwrap_or_else(|e| panic!("{committed}: {e}"))
        .into_rgba8();
    let d = raystages_lab::compare::compare(&expected, &rendered.image);
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/snapshot-diffs");
    std::fs::create_dir_all(&out).expect("target/ is writable");
    raystages::png::save(&rendered.image, &out.join(format!("{name}-actual.png"))).expect("write actual");
    raystages::png::save(&d.error_map, &out.join(format!("{name}-diff.png"))).expect("write diff");
    println!(
        "{name} on {}: FLIP mean {:.4}, max channel difference {}",
        gpu.describe(),
        d.flip_mean,
        d.max_channel
    );
    assert!(
        d.flip_mean <= FLIP_TOLERANCE,
        "{name}: FLIP mean {} above {FLIP_TOLERANCE}; see {}",
        d.flip_mean,
        out.display()
    );
}

/// The snapshot of a stage's scene: `stage4`, or `stage10-mirrors` for a scene other than the
/// first, as the stage's default output file is named.
fn snapshot_name(stage: &Stage, scene: &str) -> String {
    stage.default_output(scene).trim_end_matches(".png").to_string()
}

/// Every scene of every stage in the list, and nothing else, has a locked image.
#[test]
fn every_scene_matches_its_snapshot() {
    let mut expected = vec!["stage1.snap".to_string()];
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            let name = snapshot_name(stage, choice.name);
            check(stage, choice.name, &name);
            expected.extend([format!("{name}.snap"), format!("{name}.snap.png")]);
        }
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
