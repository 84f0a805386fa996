//! What the test binaries of the workspace share: one device per binary, and helpers for
//! renders, snapshots, images and the tools a test needs.

use std::sync::OnceLock;

use raystages::tracer::Tuning;
use raystages::{Gpu, RenderOptions, Rendered, Stage, Tracer};

/// The device, made once per test binary.
///
/// In CI it must be the adapter asked for: lavapipe through Vulkan, or llvmpipe through OpenGL
/// where `WGPU_BACKEND=gl` asks for it, so that a missing driver cannot pass as a clean run.
/// Elsewhere any adapter will do: the images are then compared under tolerances, and one line
/// says that the exact lock needs lavapipe.
pub fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
        if std::env::var_os("CI").is_some() {
            if std::env::var("WGPU_BACKEND").is_ok_and(|b| b == "gl") {
                assert_eq!(
                    gpu.info().backend,
                    wgpu::Backend::Gl,
                    "WGPU_BACKEND=gl, but {}",
                    gpu.describe()
                );
            } else {
                assert!(
                    gpu.is_reference(),
                    "CI must run on lavapipe through Vulkan, not {}",
                    gpu.describe()
                );
            }
        } else if !gpu.is_reference() {
            note_once(&format!(
                "the tests run on {}, so images are compared under tolerances; the exact lock needs \
                 lavapipe through Vulkan ({})",
                gpu.describe(),
                raystages::gpu::NO_ADAPTER_HINT
            ));
        }
        gpu
    })
}

/// Prints `line` on the terminal once per `cargo test` run, however many test binaries meet
/// it: the first to create a marker file named after the cargo process prints. It writes to the
/// terminal directly, since the test harness holds back what tests print.
pub fn note_once(line: &str) {
    use std::io::Write as _;
    let dir = crate::root().join("target/test-notes");
    let _ = std::fs::create_dir_all(&dir);
    let key: String = line.chars().filter(char::is_ascii_alphanumeric).take(40).collect();
    let marker = dir.join(format!("{}-{key}", run_id()));
    if std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(marker)
        .is_ok()
    {
        let _ = writeln!(std::io::stderr(), "note: {line}");
    }
}

/// The same number in every test binary of one `cargo test` run: cargo's process id, their
/// parent's.
#[cfg(unix)]
fn run_id() -> u32 {
    std::os::unix::process::parent_id()
}

/// Elsewhere, this binary's own: the note is said once per test binary.
#[cfg(not(unix))]
fn run_id() -> u32 {
    std::process::id()
}

/// Whether every one of `tools` is on PATH. In CI they must be; elsewhere a missing one is said
/// in one line (with `install`, how to get them) and the test skips.
pub fn has_tools(tools: &[&str], install: &str) -> bool {
    let on_path = |tool: &str| {
        std::env::var_os("PATH").is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(tool).is_file()))
    };
    let missing: Vec<&str> = tools.iter().copied().filter(|t| !on_path(t)).collect();
    if missing.is_empty() {
        return true;
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "CI must have {} ({install})",
        missing.join(", ")
    );
    note_once(&format!(
        "a window test is skipped: no {} on PATH ({install})",
        missing.join(", ")
    ));
    false
}

/// Whether `gpu` is llvmpipe through OpenGL, the second backend the tests run on.
pub fn is_llvmpipe_gl(gpu: &Gpu) -> bool {
    gpu.info().backend == wgpu::Backend::Gl && gpu.info().name.contains("llvmpipe")
}

/// llvmpipe's OpenGL, for a test that runs on it as well as on the default adapter; None (with
/// one line naming `what` is skipped) where the default adapter is that already, or where the
/// machine has none, which CI must.
pub fn llvmpipe_gl(what: &str) -> Option<Gpu> {
    if is_llvmpipe_gl(gpu()) {
        return None;
    }
    match Gpu::headless_on(wgpu::Backends::GL) {
        Ok(gl) if is_llvmpipe_gl(&gl) => Some(gl),
        found => {
            let found = found.map_or_else(|e| e.to_string(), |g| g.describe());
            assert!(
                std::env::var_os("CI").is_none(),
                "CI must have llvmpipe's OpenGL, found {found}"
            );
            note_once(&format!("{what} is skipped: no llvmpipe GL ({found})"));
            None
        }
    }
}

/// Whether `xvfb-run` is on PATH (see [`has_tools`]).
pub fn has_xvfb() -> bool {
    has_tools(&["xvfb-run"], "apt-get install xvfb xauth")
}

/// A tracer for one scene of a stage, with the committed assets.
pub fn tracer(stage: &Stage, scene: &str) -> Tracer {
    tuned_tracer(stage, scene, Tuning::default())
}

/// A tracer for one scene of a stage that runs its renders as `tuning` says.
pub fn tuned_tracer(stage: &Stage, scene: &str, tuning: Tuning) -> Tracer {
    let choice = stage
        .scene(scene)
        .unwrap_or_else(|| panic!("{} has no scene {scene}", stage.name));
    let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    Tracer::with_tuning(gpu(), stage.modules, scene, &layers, tuning).unwrap_or_else(|e| panic!("{e}"))
}

/// Renders that clear to pink first, even with the shipped `main.wgsl`, which stores every
/// pixel and so skips the clear: for the tests that look for a pixel left out.
pub fn clearing() -> Tuning {
    Tuning {
        always_clear: true,
        ..Tuning::default()
    }
}

/// Renders `scene`, with its texture `layers`, by a stage's modules: a scene the stage's list
/// does not name as it is (moved, or with other sky faces).
pub fn render_scene(
    stage: &Stage,
    scene: raystages::Scene,
    layers: &[image::RgbaImage],
    options: &RenderOptions,
) -> image::RgbaImage {
    Tracer::new(gpu(), stage.modules, scene, layers)
        .and_then(|mut t| t.render(gpu(), options))
        .unwrap_or_else(|e| panic!("{e}"))
        .image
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

/// The snapshot of a stage's scene: `stage4`, or `stage10-mirrors` for a scene other than the
/// first ([`raystages::check::snapshot_name`]).
pub fn snapshot_name(stage: &Stage, scene: &str) -> String {
    raystages::check::snapshot_name(stage, scene)
}

/// The committed image of snapshot `name` (`snapshots/<name>.snap.png`).
pub fn snapshot_image(name: &str) -> image::RgbaImage {
    raystages::check::snapshot(name).unwrap_or_else(|e| panic!("{e}"))
}

/// Pixels with a channel more than 10% of full scale ([`raystages::tolerance::FAR_OFF`]) away
/// from the snapshot's.
pub fn pixels_off(expected: &image::RgbaImage, actual: &image::RgbaImage) -> usize {
    raystages::tolerance::count_differing(expected, actual, raystages::tolerance::FAR_OFF)
}
