//! What the benchmarks of the workspace share: tracers for a stage's scene, modules with texts
//! replaced, and timing helpers.

use std::time::{Duration, Instant};

/// A tracer for one scene of a stage, with the committed assets; also the scene and layers.
pub fn tracer(
    gpu: &raystages::Gpu,
    stage: &raystages::Stage,
    choice: &raystages::SceneChoice,
) -> (raystages::Scene, Vec<image::RgbaImage>, raystages::Tracer) {
    let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    let tracer = raystages::Tracer::new(gpu, stage.modules, scene.clone(), &layers).unwrap_or_else(|e| panic!("{e}"));
    (scene, layers, tracer)
}

/// `modules` with each module's text replaced where `text` gives one. Leaked: a module's source
/// is `&'static`, and a benchmark's process is short.
pub fn replaced(
    modules: &'static [raystages::shader::Module],
    text: impl Fn(&raystages::shader::Module) -> Option<String>,
) -> &'static [raystages::shader::Module] {
    let changed: Vec<_> = modules
        .iter()
        .map(|m| match text(m) {
            Some(source) => raystages::shader::Module {
                source: Box::leak(source.into_boxed_str()),
                ..*m
            },
            None => *m,
        })
        .collect();
    Box::leak(changed.into_boxed_slice())
}

/// Median, min and max of some timings, in ms.
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    pub median: f64,
    pub min: f64,
    pub max: f64,
}

pub fn summarize(samples: &[Duration]) -> Summary {
    let mut ms: Vec<f64> = samples.iter().map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    Summary {
        median: median_of_sorted(&ms),
        min: ms[0],
        max: ms[ms.len() - 1],
    }
}

/// The median of sorted values: the middle one, or the mean of the middle two.
pub fn median_of_sorted(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Times `f` `runs` times after `warm` untimed runs.
pub fn time(warm: usize, runs: usize, mut f: impl FnMut()) -> Vec<Duration> {
    for _ in 0..warm {
        f();
    }
    (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect()
}

pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:>12} [{bar:40}] {pos}/{len} {elapsed_precise}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// Where the benchmarks write their CSV files and charts.
pub fn out_dir() -> std::path::PathBuf {
    let dir = crate::root().join("target/bench");
    std::fs::create_dir_all(&dir).expect("target/ is writable");
    dir
}
