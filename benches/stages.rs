//! `cargo bench --bench stages`: every stage's render time (dispatch plus wait) and readback
//! time, each the median of 10 after 2 warm-up renders, at three sizes (on the default
//! workgroups); then, side by side at 512 x 512, the lecture's 1 x 1 workgroups of one pixel
//! against 8 x 8 and 16 x 16 (at the default pixels per invocation), and the GPU against the
//! same scene on the CPU (the reference tracer in f32, rayon over rows). Prints a table, names
//! the adapter and writes `target/bench/stages.csv`. A word after `--` keeps only the cases whose
//! "stage scene" contains it: `cargo bench --bench stages -- stage4`.

mod common;

use std::fmt::Write as _;

use common::{RAY_STAGES, progress, summarize, time};
use raystages::tracer::Tuning;
use raystages::{Gpu, RenderOptions};

const SIZES: [(u32, u32); 3] = [(512, 512), (1280, 720), (1920, 1080)];
const WORKGROUPS: [[u32; 2]; 3] = [[1, 1], [8, 8], [16, 16]];
const RUNS: usize = 10;

fn main() {
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    println!("adapter: {}", gpu.describe());
    let mut csv = String::from(
        "stage,scene,width,height,workgroup,render_median_ms,render_min_ms,render_max_ms,readback_median_ms,readback_min_ms,readback_max_ms,rays_per_pixel,mrays_per_s\n",
    );
    // `cargo bench --bench stages -- stage4` runs only the cases whose "stage scene" names match.
    let filter = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_default();
    let cases: Vec<(&raystages::Stage, &raystages::SceneChoice)> = RAY_STAGES
        .iter()
        .flat_map(|s| s.scenes.iter().map(move |c| (*s, c)))
        .filter(|(s, c)| format!("{} {}", s.name, c.name).contains(&filter))
        .collect();
    // Each size at the default workgroups, and the other workgroup sizes at 512 x 512.
    let default = Tuning::default().workgroup;
    let others = WORKGROUPS.iter().filter(|&&wg| wg != default).count();
    let total = cases.len() * (SIZES.len() + others);
    let bar = progress(total as u64, "stages");
    let mut rows = Vec::new();
    // Kept for the CPU comparison below, so the textures are read once.
    let mut loaded = Vec::new();
    for (stage, choice) in &cases {
        let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
        // One tracer per tuning, which keeps its pipelines across the sizes.
        let mut tracers: Vec<(Tuning, raystages::Tracer)> = Vec::new();
        let mut runs = Vec::new();
        for (width, height) in SIZES {
            runs.push((width, height, default));
        }
        for wg in WORKGROUPS {
            if wg != default {
                runs.push((512, 512, wg));
            }
        }
        for (width, height, workgroup) in runs {
            // Rays are counted in a render of their own, so the timed renders do not pay for it.
            let options = RenderOptions {
                width,
                height,
                max_depth: choice.depth,
                ..RenderOptions::default()
            };
            let tuning = Tuning {
                workgroup,
                // The lecture's one pixel per invocation goes with its 1 x 1 workgroup.
                rows_per_invocation: if workgroup == [1, 1] {
                    1
                } else {
                    Tuning::default().rows_per_invocation
                },
                ..Tuning::default()
            };
            if !tracers.iter().any(|(t, _)| *t == tuning) {
                let tracer = raystages::Tracer::with_tuning(&gpu, stage.modules, scene.clone(), &layers, tuning)
                    .unwrap_or_else(|e| panic!("{e}"));
                tracers.push((tuning, tracer));
            }
            let tracer = &mut tracers.iter_mut().find(|(t, _)| *t == tuning).expect("made above").1;
            tracer.count_rays(true);
            let rays = tracer.render(&gpu, &options).expect("renders").rays;
            tracer.count_rays(false);
            let render = summarize(&time(2, RUNS, || tracer.dispatch(&gpu, &options).expect("renders")));
            let readback = summarize(&time(1, RUNS, || {
                tracer.read_back(&gpu).expect("reads");
            }));
            let mrays = rays.total as f64 / (render.median * 1e-3) / 1e6;
            let _ = writeln!(
                csv,
                "{},{},{width},{height},{}x{},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{mrays:.1}",
                stage.name,
                choice.name,
                workgroup[0],
                workgroup[1],
                render.median,
                render.min,
                render.max,
                readback.median,
                readback.min,
                readback.max,
                rays.mean()
            );
            rows.push((
                stage.name,
                choice.name,
                width,
                height,
                workgroup,
                render,
                readback,
                rays.mean(),
                mrays,
            ));
            bar.inc(1);
        }
        loaded.push((scene, layers));
    }
    bar.finish_and_clear();
    println!(
        "{:8} {:9} {:>9} {:>5}  {:>24}  {:>22}  {:>9} {:>8}",
        "stage",
        "scene",
        "size",
        "wg",
        "render ms (median min-max)",
        "readback ms (median min-max)",
        "rays/px",
        "Mrays/s"
    );
    for (stage, scene, w, h, wg, render, readback, rpp, mrays) in &rows {
        println!(
            "{stage:8} {scene:9} {:>9} {:>5}  {:>9.2} ({:>6.2}-{:>7.2})  {:>9.2} ({:>5.2}-{:>5.2})  {rpp:>9.2} {mrays:>8.1}",
            format!("{w}x{h}"),
            format!("{}x{}", wg[0], wg[1]),
            render.median,
            render.min,
            render.max,
            readback.median,
            readback.min,
            readback.max,
        );
    }
    // The same scenes on the CPU: the reference tracer in f32, rayon over rows.
    println!(
        "\nGPU (default workgroups) against the CPU reference tracer in f32 (rayon over rows), 512x512, median ms:"
    );
    let bar = progress(cases.len() as u64, "cpu");
    let mut cpu_rows = Vec::new();
    for ((stage, choice), (scene, layers)) in cases.iter().zip(&loaded) {
        let features = raystages_lab::reference::Composition::from_modules(stage.modules);
        let options: raystages_lab::reference::Options = (&RenderOptions {
            max_depth: choice.depth,
            ..RenderOptions::default()
        })
            .into();
        let cpu = summarize(&time(0, 3, || {
            raystages_lab::reference::render::<f32>(features, scene, layers, &options);
        }));
        cpu_rows.push((stage.name, choice.name, cpu));
        bar.inc(1);
    }
    bar.finish_and_clear();
    // The median render at 512 x 512 with workgroups `wg`, if that case ran.
    let median_at = |stage: &str, scene: &str, wg: [u32; 2]| {
        rows.iter()
            .find(|r| r.0 == stage && r.1 == scene && (r.2, r.3) == (512, 512) && r.4 == wg)
            .map(|r| r.5.median)
    };
    for (stage, scene, cpu) in &cpu_rows {
        let gpu_ms = median_at(stage, scene, Tuning::default().workgroup).unwrap_or(f64::NAN);
        println!(
            "{stage:8} {scene:9} GPU {gpu_ms:9.2}  CPU f32 {:9.2} ({:.2}-{:.2})  CPU/GPU {:.1}x",
            cpu.median,
            cpu.min,
            cpu.max,
            cpu.median / gpu_ms
        );
        let _ = writeln!(
            csv,
            "{stage},{scene},512,512,cpu-f32,{:.3},{:.3},{:.3},,,,,",
            cpu.median, cpu.min, cpu.max
        );
    }

    println!(
        "\nworkgroups at 512x512, median render ms (lecture's 1x1 / 8x8 / 16x16, then 1x1 / 8x8 and 1x1 / 16x16):"
    );
    for (stage, choice) in &cases {
        let pick = |wg| median_at(stage.name, choice.name, wg);
        if let (Some(a), Some(b), Some(c)) = (pick([1, 1]), pick([8, 8]), pick([16, 16])) {
            println!(
                "{:8} {:9} {a:9.2} {b:9.2} {c:9.2}   {:6.1}x {:6.1}x",
                stage.name,
                choice.name,
                a / b,
                a / c
            );
        }
    }
    let path = common::out_dir().join("stages.csv");
    std::fs::write(&path, csv).expect("write the CSV");
    println!("\nwrote {} (adapter: {})", path.display(), gpu.describe());
}
