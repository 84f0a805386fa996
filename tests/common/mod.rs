//! What the test binaries share: one device per binary, and the stage definitions, taken from
//! the stage files themselves so that the tests trace exactly what the binaries do.
#![allow(dead_code, reason = "each test binary uses a different part of this module")]

use std::sync::OnceLock;

use raystages::{Gpu, RenderOptions, Rendered, Stage, Tracer};

#[path = "../../stages/stage10.rs"]
pub mod stage10;
#[path = "../../stages/stage2.rs"]
pub mod stage2;
#[path = "../../stages/stage3.rs"]
pub mod stage3;
#[path = "../../stages/stage4.rs"]
pub mod stage4;
#[path = "../../stages/stage5.rs"]
pub mod stage5;
#[path = "../../stages/stage6.rs"]
pub mod stage6;
#[path = "../../stages/stage7.rs"]
pub mod stage7;
#[path = "../../stages/stage8.rs"]
pub mod stage8;
#[path = "../../stages/stage9.rs"]
pub mod stage9;

/// The stage files, compiled into the tests (a stage file's `main` is its binary's; the tests
/// use its `STAGE`).
pub mod stages {
    pub use super::{stage2, stage3, stage4, stage5, stage6, stage7, stage8, stage9, stage10};
}

/// Every ray stage, in order.
pub const RAY_STAGES: [&Stage; 9] = [
    &stages::stage2::STAGE,
    &stages::stage3::STAGE,
    &stages::stage4::STAGE,
    &stages::stage5::STAGE,
    &stages::stage6::STAGE,
    &stages::stage7::STAGE,
    &stages::stage8::STAGE,
    &stages::stage9::STAGE,
    &stages::stage10::STAGE,
];

/// The device, made once per test binary.
pub fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
        // In CI a missing Vulkan driver must not pass as a regression-free GL run.
        if std::env::var_os("CI").is_some() {
            assert!(
                gpu.is_reference(),
                "CI must run on lavapipe through Vulkan, not {}",
                gpu.describe()
            );
        }
        gpu
    })
}

/// A tracer for one scene of a stage, with the committed assets.
pub fn tracer(stage: &Stage, scene: &str) -> Tracer {
    let choice = stage
        .scene(scene)
        .unwrap_or_else(|| panic!("{} has no scene {scene}", stage.name));
    let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    Tracer::new(gpu(), stage.modules, scene, &layers).unwrap_or_else(|e| panic!("{e}"))
}

/// Renders one scene of a stage at its book depth.
pub fn render(stage: &Stage, scene: &str, width: u32, height: u32) -> Rendered {
    let depth = stage.scene(scene).map_or(1, |s| s.depth);
    let options = RenderOptions {
        width,
        height,
        max_depth: depth,
        ..RenderOptions::default()
    };
    tracer(stage, scene)
        .render(gpu(), &options)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Pixels with every channel below 8 of 255: a lost ray (a stack update gone wrong, a NaN).
pub fn black_pixels(image: &image::RgbaImage) -> usize {
    image.pixels().filter(|p| p[0] < 8 && p[1] < 8 && p[2] < 8).count()
}

/// Pixels still showing the pink clear colour.
pub fn pink_pixels(image: &image::RgbaImage) -> usize {
    image.pixels().filter(|p| p.0 == raystages::tracer::PINK).count()
}
