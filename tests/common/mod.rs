//! What the test binaries share: one device per binary, and the stage definitions, taken from
//! the stage files themselves so that the tests trace exactly what the binaries do.
#![allow(dead_code, reason = "each test binary uses a different part of this module")]

use std::sync::OnceLock;

use raystages::{Gpu, RenderOptions, Rendered, Stage, Tracer};

/// The stage files, compiled into the tests (a stage file's `main` is its binary's; the tests
/// use its `STAGE`), and the list of them.
#[path = "../../stages/list.rs"]
pub mod stages;

#[allow(unused_imports, reason = "not every test binary walks the list")]
pub use stages::RAY_STAGES;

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
