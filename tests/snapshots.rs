//! Every stage's image, and every scene of stage 10, locked.
//!
//! On the reference adapter (lavapipe through Vulkan) rendering is bit-exact, so the PNG is
//! compared byte for byte with the insta snapshot in `snapshots/` (review changes with
//! `cargo insta review`). On any other adapter the render is compared with the committed image
//! under a FLIP tolerance, and the actual and difference images are written to `target/`.

mod common;

use common::{gpu, pink_pixels, render, stages};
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
    let d = raystages::compare::compare(&expected, &rendered.image);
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

#[test]
fn stage2() {
    check(&stages::stage2::STAGE, "lecture", "stage2");
}

#[test]
fn stage3() {
    check(&stages::stage3::STAGE, "lecture", "stage3");
}

#[test]
fn stage4() {
    check(&stages::stage4::STAGE, "lecture", "stage4");
}

#[test]
fn stage5() {
    check(&stages::stage5::STAGE, "lecture", "stage5");
}

#[test]
fn stage6() {
    check(&stages::stage6::STAGE, "lecture", "stage6");
}

#[test]
fn stage7() {
    check(&stages::stage7::STAGE, "lecture", "stage7");
}

#[test]
fn stage8() {
    check(&stages::stage8::STAGE, "lecture", "stage8");
}

#[test]
fn stage9() {
    check(&stages::stage9::STAGE, "lecture", "stage9");
}

#[test]
fn stage10_combined() {
    check(&stages::stage10::STAGE, "combined", "stage10");
}

#[test]
fn stage10_mirrors() {
    check(&stages::stage10::STAGE, "mirrors", "stage10-mirrors");
}

#[test]
fn stage10_spheres() {
    check(&stages::stage10::STAGE, "spheres", "stage10-spheres");
}

#[test]
fn stage10_cubes() {
    check(&stages::stage10::STAGE, "cubes", "stage10-cubes");
}
