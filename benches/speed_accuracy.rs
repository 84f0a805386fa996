//! `cargo bench --bench speed_accuracy`: speed against accuracy.
//!
//! 1. The knobs that trade one for the other, on stage 10's `combined` scene at 256 x 256:
//!    the maximum depth (1-16), the stack's cut-off threshold, antialiasing samples (1, 4, 16,
//!    stratified and seeded), the method (lecture or robust), and the f32 GPU against the f64
//!    and f32 CPU reference tracers. Each is timed (median of 5) and its error measured as FLIP
//!    mean against a converged f64 reference (depth 32, 64 samples per pixel, no cut-off). And
//!    the converging window's curve: one more sample a frame while nothing changes
//!    (`raystages::progressive`), the time from the view's first frame to the end of each of its
//!    64 frames (median of 3 runs) against the error of the mean shown then.
//! 2. How cost grows: time per pixel from 128^2 to 2048^2, and stage 10's time and rays per
//!    pixel against depth, with and without the cut-off.
//! 3. The far-sphere sweep of the stability tests: the share of rays wrongly hit or missed
//!    against distance, both methods, in the three layouts.
//!
//! Writes `target/bench/speed_accuracy.csv`, `target/bench/cost.csv`, and the charts
//! `target/bench/speed_accuracy.png` and `target/bench/far_sphere.png` (copied into `docs/`
//! for the README). Labels need a TrueType font: DejaVu Sans (`apt-get install fonts-dejavu-core`).

mod charts;
mod common;

use std::fmt::Write as _;
use std::time::Instant;

use charts::{Point, chart_far_sphere, chart_speed_accuracy, pareto, register_font};
use common::{progress, summarize, time};
use raystages::{Gpu, Method, RenderOptions};
use raystages_lab::reference::{self, Composition};

const SIZE: u32 = 256;

fn main() {
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    let adapter = gpu.describe();
    println!("adapter: {adapter}");
    let stage = &common::stage10::STAGE;
    let choice = stage.scene("combined").expect("stage 10 has combined");
    let (scene, layers, mut tracer) = common::tracer(&gpu, stage, choice);
    let features = Composition::from_modules(stage.modules);
    let base = RenderOptions {
        width: SIZE,
        height: SIZE,
        max_depth: choice.depth,
        ..RenderOptions::default()
    };

    let start = Instant::now();
    let converged = RenderOptions {
        max_depth: 32,
        threshold: 0.0,
        samples: 64,
        method: Method::Robust,
        ..base
    };
    let truth = reference::render::<f64>(features, &scene, &layers, &(&converged).into()).image;
    println!(
        "converged f64 reference (depth 32, 64 samples): {:.1} s",
        start.elapsed().as_secs_f64()
    );

    let mut settings: Vec<(&'static str, String, RenderOptions)> = Vec::new();
    for depth in 1..=16 {
        settings.push((
            "depth",
            format!("depth {depth}"),
            RenderOptions {
                max_depth: depth,
                ..base
            },
        ));
    }
    for threshold in [0.0, 1.0 / 1024.0, 0.5 / 255.0, 1.0 / 64.0, 1.0 / 16.0, 0.25] {
        settings.push((
            "threshold",
            format!("cut {threshold:.4}"),
            RenderOptions {
                max_depth: 8,
                threshold,
                ..base
            },
        ));
    }
    for samples in [1, 4, 16] {
        settings.push(("samples", format!("{samples} spp"), RenderOptions { samples, ..base }));
    }
    for method in [Method::Lecture, Method::Robust] {
        settings.push(("method", method.name().to_string(), RenderOptions { method, ..base }));
    }
    let bar = progress(settings.len() as u64 + 2, "settings");
    let mut points = Vec::new();
    for (group, label, options) in settings {
        tracer.count_rays(true);
        let image = tracer.render(&gpu, &options).expect("renders").image;
        tracer.count_rays(false);
        let ms = summarize(&time(1, 5, || tracer.dispatch(&gpu, &options).expect("renders"))).median;
        let flip = f64::from(raystages_lab::compare::compare(&truth, &image).flip_mean);
        points.push(Point { group, label, ms, flip });
        bar.inc(1);
    }
    // The CPU reference tracers at the book's depth, one sample: what the GPU's f32 buys.
    let cpu = |f64_: bool| {
        let options: reference::Options = (&base).into();
        let mut image = None;
        let ms = summarize(&time(0, 3, || {
            image = Some(if f64_ {
                reference::render::<f64>(features, &scene, &layers, &options).image
            } else {
                reference::render::<f32>(features, &scene, &layers, &options).image
            })
        }))
        .median;
        (
            ms,
            f64::from(raystages_lab::compare::compare(&truth, &image.expect("rendered")).flip_mean),
        )
    };
    for (label, is_f64) in [("CPU f64", true), ("CPU f32", false)] {
        let (ms, flip) = cpu(is_f64);
        points.push(Point {
            group: "cpu",
            label: label.into(),
            ms,
            flip,
        });
        bar.inc(1);
    }
    bar.finish_and_clear();
    let gpu_4 = points.iter().find(|p| p.label == "depth 4").map_or(f64::NAN, |p| p.ms);
    // The front is of the settings, each a frame's time; the converging curve's times add up.
    let front = pareto(&points);
    points.extend(converging(&gpu, &mut tracer, &base, &truth));
    let mut csv = String::from("group,setting,ms_per_frame,flip_mean,pareto\n");
    println!("{:10} {:14} {:>10} {:>10}  pareto", "group", "setting", "ms", "FLIP");
    for (i, p) in points.iter().enumerate() {
        let on = front.contains(&i);
        println!(
            "{:10} {:14} {:>10.2} {:>10.4}  {}",
            p.group,
            p.label,
            p.ms,
            p.flip,
            if on { "*" } else { "" }
        );
        let _ = writeln!(csv, "{},{},{:.3},{:.5},{on}", p.group, p.label, p.ms, p.flip);
    }
    for p in points.iter().filter(|p| p.group == "cpu") {
        println!("{} / GPU f32 at depth 4: {:.1}x the time", p.label, p.ms / gpu_4);
    }
    let out = common::out_dir();
    std::fs::write(out.join("speed_accuracy.csv"), csv).expect("write the CSV");

    register_font();
    chart_speed_accuracy(&points, &front, &out.join("speed_accuracy.png"), &adapter);
    cost_growth(&gpu, &out);
    let distances: Vec<f64> = (0..=24)
        .map(|i| 10f64.powf(0.25 * f64::from(i)))
        .map(|d| d.max(2.0))
        .collect();
    const RAYS: usize = 4000;
    let sweeps: Vec<_> = raystages_lab::probe::Layout::ALL
        .into_iter()
        .map(|layout| {
            let sweep = |m| {
                raystages_lab::probe::far_sphere_sweep(&gpu, common::stage4::STAGE.modules, &distances, RAYS, m, layout)
                    .unwrap_or_else(|e| panic!("{e}"))
            };
            (layout.name(), sweep(Method::Lecture), sweep(Method::Robust))
        })
        .collect();
    chart_far_sphere(&sweeps, RAYS, &out.join("far_sphere.png"), &adapter);
    println!("wrote {} (adapter: {adapter})", out.display());
}

/// The converging window's frames: the view's first sample, then one more each frame, as
/// `raystages::progressive` shears the camera and averages; each frame's time from the first's
/// start (median of 3 runs), against the FLIP of the mean it shows.
fn converging(
    gpu: &Gpu,
    tracer: &mut raystages::Tracer,
    options: &RenderOptions,
    truth: &image::RgbaImage,
) -> Vec<Point> {
    use raystages::progressive::{Accumulator, jittered, offset};
    let frames = raystages::settings::MAX_SAMPLES;
    let view = tracer.scene().clone();
    let mut times: Vec<Vec<std::time::Duration>> = vec![Vec::new(); frames as usize];
    let mut means = Vec::new();
    for _ in 0..3 {
        means.clear();
        let mut mean: Option<Accumulator> = None;
        let start = Instant::now();
        for n in 0..frames {
            let mut scene = view.clone();
            scene.camera.world_from_camera = jittered(view.camera.world_from_camera, offset(n), options.height);
            tracer.set_scene(scene).expect("the view");
            let image = tracer.render(gpu, options).expect("renders").image;
            match &mut mean {
                Some(mean) => mean.add(&image),
                None => mean = Some(Accumulator::new(&image)),
            }
            let shown = mean.as_ref().expect("a sample").image();
            times[n as usize].push(start.elapsed());
            means.push(shown);
        }
    }
    tracer.set_scene(view).expect("the view");
    times
        .iter()
        .zip(&means)
        .enumerate()
        .map(|(n, (ms, image))| Point {
            group: "converging",
            label: format!("{} frame{}", n + 1, if n == 0 { "" } else { "s" }),
            ms: summarize(ms).median,
            flip: f64::from(raystages_lab::compare::compare(truth, image).flip_mean),
        })
        .collect()
}

/// Time per pixel across sizes (stage 4 and stage 10 combined), and stage 10's time and rays
/// against depth with and without the cut-off.
fn cost_growth(gpu: &Gpu, out: &std::path::Path) {
    let mut csv = String::from("table,stage,setting,width,height,median_ms,ns_per_pixel,rays_per_pixel\n");
    println!("\ntime per pixel against size (median of 5):");
    for stage in [&common::stage4::STAGE, &common::stage10::STAGE] {
        let choice = &stage.scenes[0];
        let (_, _, mut tracer) = common::tracer(gpu, stage, choice);
        tracer.count_rays(false);
        for side in [128, 256, 512, 1024, 2048] {
            let options = RenderOptions {
                width: side,
                height: side,
                max_depth: choice.depth,
                ..Default::default()
            };
            let ms = summarize(&time(1, 5, || tracer.dispatch(gpu, &options).expect("renders"))).median;
            let ns = ms * 1e6 / f64::from(side * side);
            println!("{:8} {side:>5}^2: {ms:>9.2} ms, {ns:>6.1} ns per pixel", stage.name);
            let _ = writeln!(
                csv,
                "size,{},{},{side},{side},{ms:.3},{ns:.2},",
                stage.name, choice.name
            );
        }
    }
    println!("\nstage 10 combined at 512^2 against depth: ms and rays per pixel, no cut-off / default cut-off:");
    let stage = &common::stage10::STAGE;
    let (_, _, mut tracer) = common::tracer(gpu, stage, &stage.scenes[0]);
    for depth in [1, 2, 4, 6, 8, 12, 16] {
        let mut line = format!("depth {depth:>2}:");
        for (name, threshold) in [("none", 0.0), ("default", raystages::settings::DEFAULT_THRESHOLD)] {
            let options = RenderOptions {
                max_depth: depth,
                threshold,
                ..Default::default()
            };
            tracer.count_rays(true);
            let rays = tracer.render(gpu, &options).expect("renders").rays;
            tracer.count_rays(false);
            let ms = summarize(&time(1, 5, || tracer.dispatch(gpu, &options).expect("renders"))).median;
            line += &format!("  {name}: {ms:>7.2} ms, {:.2} rays/px (max {})", rays.mean(), rays.max);
            let _ = writeln!(csv, "depth,stage10,{name} {depth},512,512,{ms:.3},,{:.3}", rays.mean());
        }
        println!("{line}  (2^depth - 1 = {})", (1u64 << depth) - 1);
    }
    std::fs::write(out.join("cost.csv"), csv).expect("write the CSV");
}
