//! The course in a real browser: `cargo run --bin web`'s pages on Chromium's WebGPU, driven
//! through the DevTools protocol. Headless Chromium here runs WebGPU on SwiftShader, with Tint
//! compiling the WGSL: a second compiler and driver, independent of naga and lavapipe.
//!
//! Where no Chromium is installed these tests say so in one line and pass; in CI (`CI` set) they
//! must run. `RAYSTAGES_CHROMIUM` names another browser binary.

mod common;

#[path = "common/browser.rs"]
#[allow(dead_code, reason = "the screenshots are the browser benchmark's, not the tests'")]
mod browser;
#[path = "browser_tests/exercises.rs"]
mod exercises;

use std::sync::{Mutex, MutexGuard};
use std::time::Instant;

use browser::{Page, Session, chromium};
use common::{RAY_STAGES, pixels_off, snapshot_image, snapshot_name};
use raystages::{SceneChoice, Stage, generated};
use raystages_web as export;

/// How far a page's image may be from the stage's snapshot on SwiftShader: its row of the
/// table the page's own check reads (`raystages::tolerance`); `cargo test -p raystages-web --test
/// browser -- --nocapture` prints the measurements.
fn swiftshader_tolerance(name: &str) -> (f32, usize, u8) {
    let t = raystages::tolerance::tolerance(raystages::tolerance::Adapter::SwiftShader, name)
        .unwrap_or_else(|| panic!("no SwiftShader tolerance measured for {name}"));
    (t.flip, t.pixels, t.channel)
}

/// A server and browser for one test, or None (after one line saying why) where, outside CI,
/// no Chromium is installed or its WebGPU finds no adapter (in CI either fails at once). The guard keeps the tests one at a time: each drives its own browser,
/// and SwiftShader shares the machine's cores. Not kept in a static, so that both end with the
/// test.
fn session() -> Option<(MutexGuard<'static, ()>, Session)> {
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());
    let guard = ONE_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let Some(path) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI must have Chromium for the browser tests (apt-get install chromium)"
        );
        common::note_once(
            "the browser tests are skipped: no chromium on PATH (apt-get install chromium, or set RAYSTAGES_CHROMIUM)",
        );
        return None;
    };
    // Asked once per test binary: the tests after the first that found none skip at once.
    static NO_ADAPTER: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    let why = "Chromium's WebGPU finds no adapter on this machine (the page says \"WebGPU found no adapter\")";
    if NO_ADAPTER.load(std::sync::atomic::Ordering::Relaxed) {
        return None;
    }
    let session = Session::start(path);
    if !session.has_adapter() {
        assert!(std::env::var_os("CI").is_none(), "CI must run the browser tests: {why}");
        NO_ADAPTER.store(true, std::sync::atomic::Ordering::Relaxed);
        common::note_once(&format!("the browser tests are skipped: {why}"));
        return None;
    }
    Some((guard, session))
}

/// The shader the binary composes for `choice` at `depth`.
fn binary_source(stage: &Stage, choice: &SceneChoice, depth: u32) -> String {
    let (scene, _) = choice.load(None).expect("the scene loads");
    generated::shader_source(
        stage.modules,
        &scene,
        generated::stack_size(stage.features(), &scene, depth),
    )
    .source
}

/// The camera the page last traced with is the window's for `orbit` (to within a few f32
/// roundings: the page takes sines and cosines in f64, glam in f32).
fn assert_camera(page: &Page, orbit: &raystages::controls::Orbit, what: &str) {
    let bytes = page.bytes("raystages.uniform()");
    let at = export::uniform_fields()
        .expect("the fields")
        .into_iter()
        .find(|f| f.path == "camera.world_from_camera")
        .expect("the camera")
        .offset as usize;
    let page_camera: Vec<f32> = bytes[at..at + 64]
        .chunks(4)
        .map(|c| f32::from_le_bytes(c.try_into().expect("four bytes")))
        .collect();
    let window_camera = orbit.world_from_camera().to_cols_array();
    for (i, (p, w)) in page_camera.iter().zip(window_camera).enumerate() {
        assert!(
            (p - w).abs() <= 1e-6 * w.abs().max(1.0),
            "{what}: the page's camera differs from the window's at {i}: {p} against {w}"
        );
    }
}

/// The page composes `expected`, the binary's WGSL, exactly; else says where they part.
fn assert_same_source(page: &Page, expected: &str, what: &str) {
    let composed = page.eval("raystages.source()");
    let composed = composed.as_str().unwrap_or_default();
    if composed != expected {
        let at = composed
            .chars()
            .zip(expected.chars())
            .take_while(|(a, b)| a == b)
            .count();
        let rest = |s: &str| s.chars().skip(at).take(60).collect::<String>();
        let line = expected.chars().take(at).filter(|&c| c == '\n').count() + 1;
        panic!(
            "{what}: the page's WGSL is not the binary's from line {line} on: {:?} against {:?}",
            rest(composed),
            rest(expected)
        );
    }
}

fn stage(name: &str) -> &'static Stage {
    raystages::stages::by_name(name).expect("a stage of the list")
}

/// Every ray stage's page, and every scene of stage 10, traces its snapshot's image within the
/// stated tolerance, with the very WGSL the binary composes, and says nothing in its console.
#[test]
fn every_stage_page_matches_its_snapshot() {
    let Some((_one, session)) = session() else { return };
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            let path = format!("{}.html?scene={}", stage.name, choice.name);
            let name = snapshot_name(stage, choice.name);
            let page = Page::open(&session, &path);
            let depth = export::page_options(choice).max_depth;
            assert_same_source(&page, &binary_source(stage, choice, depth), &path);
            let image = page.image();
            let snapshot = snapshot_image(&name);
            let d = raystages_lab::compare::compare(&snapshot, &image);
            let off = pixels_off(&snapshot, &image);
            let out = raystages_lab::root().join("target/browser");
            std::fs::create_dir_all(&out).expect("target/ is writable");
            raystages::png::save(&image, &out.join(format!("{name}.png"))).expect("write the page's image");
            println!(
                "{name} on SwiftShader: FLIP mean {:.6}, {off} pixels more than 10% off, max channel difference {}",
                d.flip_mean, d.max_channel
            );
            let (flip, pixels, channel) = swiftshader_tolerance(&name);
            assert!(
                d.flip_mean <= flip && off <= pixels && d.max_channel <= channel,
                "{name} on SwiftShader: FLIP mean {}, {off} pixels off, channel {}, against ({flip}, {pixels}, {channel}); see {}",
                d.flip_mean,
                d.max_channel,
                out.display()
            );
            page.assert_console_clean(&path);
        }
    }
}

/// Stage 1's page prints the lecture's sum, as the binary does.
#[test]
fn stage1_page_adds_the_arrays() {
    let Some((_one, session)) = session() else { return };
    let page = Page::open(&session, "stage1.html");
    page.idle();
    let sum = page.eval("raystages.sum()");
    let snap = std::fs::read_to_string(raystages_lab::root().join("snapshots/stage1.snap")).expect("stage1.snap");
    let expected = snap.splitn(3, "---\n").nth(2).expect("insta's header").trim_end();
    assert_eq!(sum.as_str(), Some(expected));
    page.assert_console_clean("stage1.html");
}

/// The window's controls on the page: a light key and a drag each change the image; the
/// opposite key and R bring back the first image byte for byte; M and the depth keys change
/// the pipeline as the binary would compose it.
#[test]
fn controls_change_the_image_and_reset_restores_it() {
    let Some((_one, session)) = session() else { return };
    let page = Page::open(&session, "stage4.html");
    let first = page.image();
    page.key("ArrowLeft");
    let lit = page.image();
    assert!(lit != first, "the left arrow did not move the light");
    page.key("ArrowRight");
    assert!(page.image() == first, "the light did not come back");
    assert!(
        page.rgba("raystages.shown()") == first,
        "the canvas does not show the traced image"
    );
    let stage4 = stage("stage4");
    let (scene, _) = stage4.scenes[0].load(None).expect("the scene loads");
    let mut orbit = raystages::controls::Orbit::for_scene(&scene);
    page.drag(60.0);
    let turned = page.image();
    assert!(turned != first, "the drag did not turn the camera");
    orbit.drag(60.0, 0.0);
    assert_camera(&page, &orbit, "after the drag");
    page.wheel(-100.0);
    orbit.zoom(100.0 / raystages::controls::PIXELS_PER_LINE as f32);
    assert_camera(&page, &orbit, "after the wheel");
    page.key("r");
    assert!(page.image() == first, "R did not restore the image");
    page.key("m");
    let robust = page.image();
    assert_eq!(page.eval("raystages.state().method"), 1, "M did not switch the method");
    let d = raystages_lab::compare::compare(&snapshot_image("stage4-robust"), &robust);
    let (flip, pixels, _) = swiftshader_tolerance("stage4-robust");
    assert!(
        d.flip_mean <= flip && pixels_off(&snapshot_image("stage4-robust"), &robust) <= pixels,
        "M: the robust image is FLIP {} from stage4-robust",
        d.flip_mean
    );
    page.assert_console_clean("stage4.html");

    // Stage 10's depth keys recompose the shader with the stack the binary would size.
    let page = Page::open(&session, "stage10.html");
    page.idle();
    page.key("]");
    page.idle();
    let stage = stage("stage10");
    let choice = &stage.scenes[0];
    assert_eq!(page.eval("raystages.state().depth"), choice.depth + 1);
    let source = binary_source(stage, choice, choice.depth + 1);
    assert_same_source(&page, &source, "stage10.html after ]");
    // The generated prelude is shown read only, at the depth traced.
    let view = "document.querySelector('#prelude textarea')";
    assert_eq!(page.eval(&format!("{view}.readOnly")), true, "the prelude is read only");
    let shown = page.eval(&format!("{view}.value"));
    let prelude = source.split("// ---- scene.wgsl ----").next().expect("a prelude");
    assert_eq!(
        Some(prelude.strip_prefix("// ---- prelude.wgsl ----\n").unwrap_or(prelude)),
        shown.as_str(),
        "the page shows the prelude it traces with"
    );
    page.assert_console_clean("stage10.html");
}

/// The far slider's keys: six presses of F put stage 4 at 1e5 scene sizes, where the page traces
/// the very WGSL the binary composes there, with the binary's camera and light to the bit, by
/// each method (the robust one about the scene's centre), and its line counts the pixels that
/// moving changed, by the robust method beside the lecture's; R brings it home.
#[test]
fn far_puts_the_scene_where_the_binary_does() {
    let Some((_one, session)) = session() else { return };
    let page = Page::open(&session, "stage4.html");
    let first = page.image();
    for _ in 0..6 {
        page.key("f");
    }
    page.idle();
    let stage4 = stage("stage4");
    let (home, _) = stage4.scenes[0].load(None).expect("the scene loads");
    let at = raystages::Placement { far: 1e5, scale: 1.0 };
    let placed = home.placed(at);
    assert_traces(&page, stage4, &placed, "stage4.html at far 1e5");
    let status = page.eval("document.getElementById('status').textContent");
    let status = status.as_str().unwrap_or_default();
    let line = status
        .split("far 1e5, scale 1: ")
        .nth(1)
        .unwrap_or_else(|| panic!("{status}"));
    let moved: usize = line
        .split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{status}"));
    println!("far 1e5 on the page: {moved} pixels moved");
    // Measured 35,400 (tests/stability/far.rs counts from far 1).
    assert!((34_000..=37_000).contains(&moved), "{status}");
    // M: the robust method traces the placed scene about its centre, as the binary does.
    page.key("m");
    page.idle();
    let robust = raystages::tracer::Tuning::default().scene_for(&placed, raystages::Method::Robust);
    assert_traces(&page, stage4, &robust, "stage4.html at far 1e5, robust");
    // Its line says what each method moved, as the binary's: the robust none, the lecture's acne.
    let status = page.eval("document.getElementById('status').textContent");
    let status = status.as_str().unwrap_or_default();
    let counts: Vec<usize> = status
        .split("; robust: ")
        .nth(1)
        .map(|rest| rest.split([' ', ',']).filter_map(|w| w.parse().ok()).take(2).collect())
        .unwrap_or_default();
    assert!(
        matches!(counts[..], [robust, lecture] if robust <= 30 && (34_000..=37_000).contains(&lecture)),
        "{status}"
    );
    page.key("r");
    assert!(page.image() == first, "R did not bring the scene home");
    assert_eq!(page.eval("raystages.state().far"), 0);
    page.assert_console_clean("stage4.html");
}

/// That the page traces `scene` as the binary would: its WGSL, and its uniform's camera and light
/// to the bit.
fn assert_traces(page: &Page, stage: &Stage, scene: &raystages::Scene, what: &str) {
    let stack = generated::stack_size(stage.features(), scene, 1);
    assert_same_source(
        page,
        &generated::shader_source(stage.modules, scene, stack).source,
        what,
    );
    let bytes = page.bytes("raystages.uniform()");
    let expected = raystages::tracer::uniform(scene, &raystages::RenderOptions::default(), 0);
    let expected = bytemuck::bytes_of(&expected);
    for f in export::uniform_fields().expect("the fields") {
        if f.path == "camera.world_from_camera" || f.path == "light.position" {
            let (at, len) = (f.offset as usize, if f.path.starts_with("camera") { 64 } else { 12 });
            assert_eq!(
                bytes[at..at + len],
                expected[at..at + len],
                "{what}: the page's {}",
                f.path
            );
        }
    }
}

/// L on stage 7's page shows the labelled sky faces, as `--sky labelled` renders them, and R
/// the sea's again.
#[test]
fn l_shows_the_labelled_sky_on_the_page() {
    let Some((_one, session)) = session() else { return };
    let page = Page::open(&session, "stage7.html");
    let first = page.image();
    page.key("l");
    page.wait_until(
        "raystages.state().sky === 'labelled' && raystages.page.traced?.sky === 'labelled'",
        "the labelled sky",
    );
    page.idle();
    let labelled = page.image();
    let stage7 = stage("stage7");
    let (scene, layers) = stage7.scenes[0]
        .load_with(None, raystages::sky::Sky::Labelled)
        .expect("loads");
    let expected = common::render_scene(stage7, scene, &layers, &raystages::RenderOptions::default());
    let d = raystages_lab::compare::compare(&expected, &labelled);
    let off = pixels_off(&expected, &labelled);
    println!(
        "stage7 --sky labelled on the page: FLIP {:.5}, {off} pixels off",
        d.flip_mean
    );
    // Measured: FLIP 0.0033 and 45 pixels; held to stage 7's bounds over the sea (0.0098 and 90).
    let (flip, pixels, _) = swiftshader_tolerance("stage7");
    assert!(
        d.flip_mean <= flip && off <= pixels,
        "L: FLIP {} and {off} pixels from --sky labelled",
        d.flip_mean
    );
    page.key("r");
    page.wait_until("raystages.page.traced?.sky === 'sea'", "the sea again");
    page.idle();
    assert!(page.image() == first, "R did not bring back the sea");
    page.assert_console_clean("stage7.html");
}

/// Left alone, the page converges as the window does: after N frames it shows the mean of N
/// samples per pixel, the image `--samples N` renders headless within a stated tolerance,
/// nearer after 16 than after 4, and its status says how many samples it holds. The page opens
/// at one sample; its "converge to" menu asks for 4, then 16, which go on from the 4.
#[test]
fn the_page_converges_to_the_samples_render() {
    let Some((_one, session)) = session() else { return };
    let stage5 = stage("stage5");
    let mut last = f32::MAX;
    // Measured on SwiftShader at 512 x 512: FLIP 0.0033 after 4 frames and 0.0013 after 16; the
    // bounds are about 1.5 times those.
    let page = Page::open(&session, "stage5.html");
    assert_eq!(page.eval("raystages.samples()"), 1);
    for (n, flip_bound) in [(4, 0.0050), (16, 0.0020)] {
        page.eval(&format!(
            "(() => {{ const menu = document.getElementById('converge'); menu.value = '{n}'; menu.dispatchEvent(new Event('change')); }})()"
        ));
        page.wait_until(&format!("raystages.samples() === {n}"), "the samples");
        page.idle();
        let status = page.eval("document.getElementById('status').textContent");
        assert!(
            status.as_str().is_some_and(|s| s.ends_with(&format!("· {n} samples"))),
            "{status}"
        );
        let options = raystages::RenderOptions {
            samples: n,
            ..raystages::RenderOptions::default()
        };
        let samples = common::tracer(stage5, "lecture")
            .render(common::gpu(), &options)
            .expect("renders")
            .image;
        let d = raystages_lab::compare::compare(&samples, &page.image()).flip_mean;
        println!("the page after {n} frames: FLIP {d:.5} from --samples {n}");
        assert!(
            d <= flip_bound && d < last,
            "after {n} frames: FLIP {d} from --samples {n} (bound {flip_bound}, after fewer {last})"
        );
        last = d;
    }
    page.assert_console_clean("stage5.html");
}

/// Live editing: a module that no longer compiles is named with its line and the last image
/// stays; an edit that changes a colour changes the image, soon after the typing stops.
#[test]
fn an_edit_recompiles_and_a_mistake_keeps_the_image() {
    let Some((_one, session)) = session() else { return };
    let page = Page::open(&session, "stage4.html");
    let first = page.image();
    let shadow = page.module_text("shadow");
    let broken = shadow.replacen("return", "retrun", 1);
    let line = shadow[..shadow.find("return").expect("shadow.wgsl returns")]
        .lines()
        .count();
    page.edit("shadow", &broken);
    page.wait_until("raystages.page.error !== null", "the broken edit");
    let error = page.error();
    assert!(
        error.contains(&format!("shadow.wgsl line {line}")),
        "the error names no module and line: {error}"
    );
    assert!(page.image() == first, "a failed compile changed the image");
    page.edit("shadow", &shadow);
    page.wait_until("raystages.page.error === null", "the mended edit");
    assert!(page.image() == first, "the mended module traces another image");

    let color = page.module_text("color");
    let red = color.replace("return material(h.material).color;", "return vec3f(1.0, 0.0, 0.0);");
    assert_ne!(red, color, "color.wgsl's albedo is not as this test expects");
    let frames = page.idle();
    let start = Instant::now();
    page.edit("color", &red);
    page.wait_until(&format!("raystages.page.frames > {frames}"), "the colour edit");
    let took = start.elapsed();
    let redder = page.image();
    assert!(redder != first, "the colour edit did not change the image");
    println!("an edit to color.wgsl showed after {} ms", took.as_millis());
    // The page waits 0.15 s after the last keystroke, then Tint and SwiftShader compile the
    // shader and trace the frame (the README gives the time measured).
    assert!(
        took.as_secs_f64() < 2.0,
        "the edit took {} ms to show",
        took.as_millis()
    );
    page.assert_console_clean("stage4.html edits");
}
