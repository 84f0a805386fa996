//! `cargo bench -p raystages-web --bench web`: each stage's frame time in the browser (the `web` binary's pages on
//! headless Chromium's WebGPU, SwiftShader here) beside the native one (wgpu on this machine's
//! adapter), measured in one run: the median of 7 frames after 2 warm-up frames each, at the
//! pages' 512 x 512. A frame is the pink clear and the trace (natively: `Tracer::dispatch`; in
//! the page: submit to `onSubmittedWorkDone`, with the display pass). Writes
//! `target/bench/web.csv`.
//!
//! `cargo bench -p raystages-web --bench web -- --screenshots` also writes the guide's pictures of the page
//! (`docs/web-*.png`): stage 4's exercise failing the check (with the difference view) and
//! passing it; `--only-screenshots` writes them without timing the pages.

#[path = "../tests/common/browser.rs"]
#[allow(
    dead_code,
    reason = "the benchmark drives fewer of the page's controls than the tests"
)]
mod browser;
mod common;

use common::{RAY_STAGES, median_of_sorted, summarize, time};
use raystages::Gpu;
use raystages_web as export;

const WARM: usize = 2;
const RUNS: usize = 7;

fn main() {
    let screenshots = std::env::args().any(|a| a == "--screenshots");
    let Some(chromium) = browser::chromium() else {
        eprintln!("web: the browser benchmark needs Chromium: apt-get install chromium, or set RAYSTAGES_CHROMIUM");
        std::process::exit(2);
    };
    if std::env::args().any(|a| a == "--only-screenshots") {
        write_screenshots(&browser::Session::start(chromium));
        return;
    }
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    let cases: Vec<_> = RAY_STAGES
        .iter()
        .flat_map(|s| s.scenes.iter().map(move |c| (*s, c)))
        .collect();
    let bar = common::progress(2 * cases.len() as u64, "web");
    // Natively first, before the browser starts, so that its start-up does not share the cores.
    let native: Vec<f64> = cases
        .iter()
        .map(|(stage, choice)| {
            let options = export::page_options(choice);
            let (_, _, mut tracer) = common::tracer(&gpu, stage, choice);
            tracer.compile(&gpu, &options).unwrap_or_else(|e| panic!("{e}"));
            let dispatch = || tracer.dispatch(&gpu, &options).unwrap_or_else(|e| panic!("{e}"));
            bar.inc(1);
            summarize(&time(WARM, RUNS, dispatch)).median
        })
        .collect();
    let session = browser::Session::start(chromium);
    let mut rows = Vec::new();
    for ((stage, choice), native) in cases.iter().zip(native) {
        let page = browser::Page::open(&session, &format!("{}.html?scene={}", stage.name, choice.name));
        let times = page.eval(&format!(
            "raystages.time({}).then((ms) => JSON.stringify(ms))",
            WARM + RUNS
        ));
        let ms: Vec<f64> = serde_json::from_str(times.as_str().expect("JSON")).expect("frame times");
        let mut ms = ms[WARM..].to_vec();
        ms.sort_by(f64::total_cmp);
        rows.push((stage.name, choice.name, median_of_sorted(&ms), native));
        bar.inc(1);
    }
    bar.finish_and_clear();
    println!("native: {}; browser: headless Chromium's WebGPU", gpu.describe());
    println!("\n| stage | scene | browser (SwiftShader) | native | browser / native |");
    println!("|---|---|---|---|---|");
    let mut csv = String::from("stage,scene,browser_median_ms,native_median_ms\n");
    for (stage, scene, browser, native) in &rows {
        println!(
            "| {stage} | {scene} | {browser:.1} ms | {native:.1} ms | {:.1}x |",
            browser / native
        );
        csv += &format!("{stage},{scene},{browser:.3},{native:.3}\n");
    }
    let path = common::out_dir().join("web.csv");
    std::fs::write(&path, csv).expect("write the CSV");
    println!("\nwrote {}", path.display());
    if screenshots {
        write_screenshots(&session);
    }
}

/// Stage 4's page with its exercise failing the check (the difference view) and passing it,
/// into `docs/`: the guide shows no picture of the page with the course's module in its editor
/// before the exercise, since that is the answer.
fn write_screenshots(session: &browser::Session) {
    let docs = raystages_lab::root().join("docs");
    let page = browser::Page::open(session, "stage4.html");
    page.idle();
    let save = |name: &str| {
        let path = docs.join(name);
        std::fs::write(&path, page.screenshot()).expect("write a screenshot");
        println!("wrote {}", path.display());
    };
    let shadow = page.module_text("shadow");
    // The exercise: its starting point fails the check, shown with D and the check's line and
    // image; the answer passes.
    let checked = |text: &str| {
        let json = serde_json::to_string(text).expect("JSON");
        page.wait_until(&format!("raystages.exercise.verdict()?.text === {json}"), "the check");
        page.idle();
    };
    let start = raystages::exercise::find("shadow")
        .expect("stage 4's exercise")
        .exercise
        .starting_point();
    page.eval("document.getElementById('exercise-start').click()");
    checked(&start);
    page.key("d");
    save("web-exercise-fails.png");
    page.key("d");
    page.edit("shadow", &shadow);
    checked(&shadow);
    save("web-exercise-passes.png");
    page.eval("document.getElementById('exercise-restore').click()");
    page.idle();
}
