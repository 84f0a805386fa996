//! `cargo bench -p raystages-lab --bench breakdown [-- FILTER]`: where a render's time goes, stage by stage, at
//! 512 x 512 with rays not counted. A render (`Tracer::dispatch`) writes the uniform, dispatches
//! the tracer and waits; the framework skips the lecture's pink clear where the shipped
//! `main.wgsl` stores every pixel, but the variants below change `main` and clear, so the parts
//! are of a render that clears too (`cleared`, with `Tuning::always_clear`). Each part is
//! timed on its own:
//!
//! - `submit`: an empty command buffer submitted and waited for, the fixed cost of any render;
//! - `upload`: the scene uniform written, submitted and waited for, less `submit`;
//! - `clear`: the pink clear alone, less `submit`;
//! - `launch`: a render whose shader returns at once, less the three above: what the driver
//!   spends to run the workgroups of the image when they do nothing;
//! - `store`: a render whose shader stores black without tracing, less the empty one;
//! - `trace`: a render that traces every pixel but stores nothing, less the empty one;
//! - `rest`: what the parts do not add up to in `cleared`;
//! - and the render as the framework makes it, without the clear (`render`), at 512 x 512, at
//!   1 x 1 and at 128 x 128.
//!
//! Then the whole render at 512 x 512 for each workgroup shape of `SHAPES`, and at the default
//! shape for each count of pixels per invocation of `ROWS`, as a share of the default's time
//! (`Tuning::default`), all in turn, round after round.
//!
//! Last, how far each stage is from what the CPU's arithmetic allows: its floating-point
//! operations per pixel, counted on the f32 reference port of its shader
//! (`reference::count_flop`), against this machine's peak, measured first with fused
//! multiply-adds on every core (8-wide AVX2, two operations each); the bound is the time those
//! operations would take at that peak, and its share is that bound over `render`.
//!
//! All the variants of a stage are timed in turn, round after round (15 rounds, medians), so that
//! the machine's drift hits them alike. Writes `target/bench/breakdown.csv`. A word after `--`
//! keeps only the cases whose "stage scene" contains it.

mod common;

use std::fmt::Write as _;
use std::time::Instant;

use common::{RAY_STAGES, median_of_sorted};
use raystages::shader::Module;
use raystages::tracer::Tuning;
use raystages::{Gpu, RenderOptions, Tracer};

const RUNS: usize = 15;

/// Workgroup shapes to try, x by y; those over the device's limits are left out.
const SHAPES: [[u32; 2]; 9] = [
    [8, 8],
    [16, 16],
    [32, 8],
    [64, 4],
    [8, 32],
    [32, 16],
    [16, 32],
    [32, 32],
    [64, 16],
];
/// Pixels per invocation to try at the default workgroup shape, beside the default's.
const ROWS: [u32; 4] = [1, 2, 3, 4];
const SIZE: u32 = 512;

/// How `main`'s body is changed for a variant.
#[derive(Clone, Copy)]
enum Body {
    /// As shipped.
    Shipped,
    /// Each pixel returns at once: what the generated entry point costs.
    Empty,
    /// Stores black at every pixel, traces nothing.
    StoreOnly,
    /// Traces every pixel, stores nothing: the store is behind a test no colour passes, against
    /// a value of the uniform, which the compiler cannot know (with the scene's materials in the
    /// shader it can tell that no colour is -1, and would drop the tracing).
    TraceOnly,
}

/// `main.wgsl` with its one pixel's body (`trace_pixel`) changed as `body` says; the generated
/// entry point around it stays.
fn main_module(shipped: &str, body: Body) -> String {
    let body_of = |function: &str| {
        let start = shipped
            .find(function)
            .unwrap_or_else(|| panic!("main.wgsl has {function}"));
        let open = start + shipped[start..].find('{').expect("a body");
        let close = open + shipped[open..].find("\n}\n").expect("the body ends at a closing brace");
        (open, close)
    };
    // The overrides that the tracer always sets must stay in use, or naga drops them and the
    // pipeline refuses the constants.
    let keep = "    _ = COUNT_RAYS; _ = SAMPLE_GRID;\n";
    let ((open, close), new_body) = match body {
        Body::Shipped => return shipped.to_string(),
        Body::Empty => (
            body_of("fn trace_pixel("),
            format!("{{\n{keep}    _ = pixel; _ = size;"),
        ),
        // Every pixel of the invocation is still stored, black.
        Body::StoreOnly => (
            body_of("fn trace_pixel("),
            format!(
                "{{\n{keep}    if all(pixel < size) {{\n        textureStore(output, pixel, vec4f(0.0, 0.0, 0.0, 1.0));\n    }}"
            ),
        ),
        Body::TraceOnly => {
            let (open, close) = body_of("fn trace_pixel(");
            let guard = "if all(pixel < size) {";
            let body = &shipped[open..close];
            assert!(body.contains(guard), "main.wgsl guards its store with {guard}");
            let traced = body.replace(
                guard,
                "if all(pixel < size) && all(color == vec3f(-1.0 - f32(params.seed))) {",
            );
            ((open, close), traced)
        }
    };
    format!("{}{}{}", &shipped[..open], new_body, &shipped[close..])
}

/// The stage's modules with `main` changed.
fn modules(stage: &raystages::Stage, body: Body) -> &'static [Module] {
    common::replaced(stage.modules, |m| {
        (m.name == "main").then(|| main_module(m.source, body))
    })
}

fn main() {
    let filter = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_default();
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    println!("adapter: {}", gpu.describe());
    let peak = fma_peak();
    match peak {
        Some((threads, flops)) => println!("FMA peak: {:.1} GFLOP/s on {threads} threads", flops / 1e9),
        None => println!("FMA peak: this CPU has no AVX2 FMA; the FLOP bound is left out"),
    }
    let mut flop_table = format!(
        "{:<20}{:>12}{:>12}{:>12}{:>12}\n",
        "FLOP bound", "FLOP/pixel", "bound ms", "render ms", "share"
    );
    let cases: Vec<_> = RAY_STAGES
        .iter()
        .flat_map(|s| s.scenes.iter().map(move |c| (*s, c)))
        .filter(|(s, c)| format!("{} {}", s.name, c.name).contains(&filter))
        .collect();
    let bar = common::progress(cases.len() as u64, "breakdown");
    let names = [
        "render", "cleared", "submit", "upload", "clear", "launch", "store", "trace", "rest", "at 1x1", "at 128²",
    ];
    let mut table = format!(
        "{:<20}{}\n",
        "median ms",
        names.iter().map(|n| format!("{n:>9}")).collect::<String>()
    );
    // `share`: of `cleared` for the parts, of the default shape's time for the workgroup shapes,
    // and the bound over `render` for the FLOP bound.
    let mut csv = String::from("stage,scene,part,median_ms,share\n");
    let limits = gpu.device.limits();
    let shapes: Vec<[u32; 2]> = SHAPES
        .into_iter()
        .filter(|&[x, y]| {
            x * y <= limits.max_compute_invocations_per_workgroup
                && x <= limits.max_compute_workgroup_size_x
                && y <= limits.max_compute_workgroup_size_y
        })
        .collect();
    let default = raystages::tracer::Tuning::default();
    // Each layout: a workgroup shape and the pixels per invocation, named `XxY`, or `XxY/R` where
    // R is not the default's.
    let layouts: Vec<([u32; 2], u32)> = shapes
        .iter()
        .map(|&s| (s, default.rows_per_invocation))
        .chain(
            ROWS.into_iter()
                .filter(|&r| r != default.rows_per_invocation)
                .map(|r| (default.workgroup, r)),
        )
        .collect();
    let layout_name = |([x, y], rows): ([u32; 2], u32)| {
        if rows == default.rows_per_invocation {
            format!("{x}x{y}")
        } else {
            format!("{x}x{y}/{rows}")
        }
    };
    let mut shape_table = format!(
        "{:<20}{}\n",
        "share of the default",
        layouts
            .iter()
            .map(|&l| format!("{:>9}", layout_name(l)))
            .collect::<String>()
    );
    for (stage, choice) in &cases {
        let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
        let bodies = [Body::Shipped, Body::Empty, Body::StoreOnly, Body::TraceOnly];
        let clearing = raystages_lab::testing::clearing();
        let mut tracers: Vec<Tracer> = bodies
            .iter()
            .map(|&b| {
                Tracer::with_tuning(&gpu, modules(stage, b), scene.clone(), &layers, clearing)
                    .unwrap_or_else(|e| panic!("{e}"))
            })
            .collect();
        let options = |size: u32| RenderOptions {
            width: size,
            height: size,
            max_depth: choice.depth,
            ..RenderOptions::default()
        };
        // The variants' changed `main` clears to pink first (`Tracer::clears_to_pink`), and the parts are
        // differences between their times, so the shipped shader's render they add up to clears
        // too; `plain` is the render as the framework makes it, without the clear.
        for t in &mut tracers {
            t.count_rays(false);
        }
        let mut plain = Tracer::new(&gpu, stage.modules, scene.clone(), &layers).unwrap_or_else(|e| panic!("{e}"));
        plain.count_rays(false);
        // The shipped shader at three sizes: the small ones in tracers of their own, so that
        // each keeps its image and pipeline.
        let mut small: Vec<Tracer> = [1, 128]
            .iter()
            .map(|_| {
                let mut t = Tracer::new(&gpu, stage.modules, scene.clone(), &layers).unwrap_or_else(|e| panic!("{e}"));
                t.count_rays(false);
                t
            })
            .collect();
        let uniform = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("uniform, timed"),
            size: std::mem::size_of::<raystages::scene::SceneUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bytes = raystages::tracer::uniform(&scene, &options(SIZE), 0);
        // Two untimed rounds: compiles, and the first dispatch of each pipeline.
        let mut times: Vec<Vec<f64>> = vec![Vec::new(); 10];
        for round in 0..RUNS + 2 {
            let mut sample = Vec::new();
            for t in &mut tracers {
                sample.push(timed(|| t.dispatch(&gpu, &options(SIZE)).expect("renders")));
            }
            sample.push(timed(|| plain.dispatch(&gpu, &options(SIZE)).expect("renders")));
            for (t, size) in small.iter_mut().zip([1, 128]) {
                sample.push(timed(|| t.dispatch(&gpu, &options(size)).expect("renders")));
            }
            sample.push(timed(|| submit(&gpu, None)));
            sample.push(timed(|| {
                gpu.queue.write_buffer(&uniform, 0, bytemuck::bytes_of(&bytes));
                submit(&gpu, None);
            }));
            let view = tracers[0].output_view().expect("rendered");
            sample.push(timed(|| submit(&gpu, Some(view))));
            if round >= 2 {
                for (all, s) in times.iter_mut().zip(sample) {
                    all.push(s);
                }
            }
        }
        let [
            cleared,
            empty,
            store_only,
            trace_only,
            render,
            at1,
            at128,
            submit_ms,
            upload_ms,
            clear_ms,
        ] = times
            .into_iter()
            .map(|mut t| {
                t.sort_by(f64::total_cmp);
                median_of_sorted(&t)
            })
            .collect::<Vec<_>>()
            .try_into()
            .expect("ten timings");
        let upload = upload_ms - submit_ms;
        let clear = clear_ms - submit_ms;
        let launch = empty - submit_ms - upload - clear;
        let store = store_only - empty;
        let trace = trace_only - empty;
        let rest = cleared - (submit_ms + upload + clear + launch + store + trace);
        let parts = [
            render, cleared, submit_ms, upload, clear, launch, store, trace, rest, at1, at128,
        ];
        let _ = writeln!(
            table,
            "{:<20}{}",
            format!("{} {}", stage.name, choice.name),
            parts.iter().map(|p| format!("{p:>9.3}")).collect::<String>()
        );
        let mut by_shape: Vec<Tracer> = layouts
            .iter()
            .map(|&(workgroup, rows)| {
                let tuning = Tuning {
                    workgroup,
                    rows_per_invocation: rows,
                    ..Tuning::default()
                };
                let mut t = Tracer::with_tuning(&gpu, stage.modules, scene.clone(), &layers, tuning)
                    .unwrap_or_else(|e| panic!("{e}"));
                t.count_rays(false);
                t
            })
            .collect();
        let mut shape_times = vec![Vec::new(); layouts.len()];
        for round in 0..RUNS + 2 {
            for (t, all) in by_shape.iter_mut().zip(&mut shape_times) {
                let ms = timed(|| t.dispatch(&gpu, &options(SIZE)).expect("renders"));
                if round >= 2 {
                    all.push(ms);
                }
            }
        }
        let shape_medians: Vec<f64> = shape_times
            .into_iter()
            .map(|mut t| {
                t.sort_by(f64::total_cmp);
                median_of_sorted(&t)
            })
            .collect();
        let base = layouts
            .iter()
            .position(|&l| l == (default.workgroup, default.rows_per_invocation))
            .map_or(f64::NAN, |i| shape_medians[i]);
        let _ = writeln!(
            shape_table,
            "{:<20}{}",
            format!("{} {}", stage.name, choice.name),
            shape_medians
                .iter()
                .map(|m| format!("{:>9.3}", m / base))
                .collect::<String>()
        );
        for (&layout, m) in layouts.iter().zip(&shape_medians) {
            let _ = writeln!(
                csv,
                "{},{},workgroup {},{m:.4},{:.4}",
                stage.name,
                choice.name,
                layout_name(layout),
                m / base
            );
        }
        let features = raystages_lab::reference::Composition::from_modules(stage.modules);
        let flop = raystages_lab::reference::count_flop(features, &scene, &layers, &(&options(SIZE)).into());
        let per_pixel = flop as f64 / f64::from(SIZE * SIZE);
        if let Some((_, flops)) = peak {
            let bound = flop as f64 / flops * 1e3;
            let _ = writeln!(
                flop_table,
                "{:<20}{per_pixel:>12.0}{bound:>12.3}{render:>12.3}{:>12.3}",
                format!("{} {}", stage.name, choice.name),
                bound / render
            );
            let _ = writeln!(
                csv,
                "{},{},flop bound,{bound:.4},{:.4}",
                stage.name,
                choice.name,
                bound / render
            );
        }
        let _ = writeln!(csv, "{},{},flop per pixel,{per_pixel:.1},", stage.name, choice.name);
        for (name, value) in names.iter().zip(parts) {
            let _ = writeln!(
                csv,
                "{},{},{name},{value:.4},{:.4}",
                stage.name,
                choice.name,
                value / cleared
            );
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    println!("{table}");
    println!("rest: what the parts do not add up to (the trace and the store overlap in one pass)\n");
    println!("{shape_table}");
    if peak.is_some() {
        println!("{flop_table}");
    }
    let path = common::out_dir().join("breakdown.csv");
    std::fs::write(&path, csv).expect("target/bench is writable");
    println!("wrote {}", path.display());
}

fn timed(f: impl FnOnce()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_secs_f64() * 1e3
}

/// Submits a command buffer, with the pink clear of `clear` if given, and waits.
fn submit(gpu: &Gpu, clear: Option<&wgpu::TextureView>) {
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("timed") });
    if let Some(view) = clear {
        raystages::tracer::encode_pink_clear(&mut encoder, view);
    }
    gpu.queue.submit([encoder.finish()]);
    gpu.wait().expect("the device answers");
}

/// Floating-point operations per second that fused multiply-adds reach on every core: threads
/// and the rate, or None where the CPU has no AVX2 FMA.
fn fma_peak() -> Option<(usize, f64)> {
    #[cfg(target_arch = "x86_64")]
    {
        if !(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")) {
            return None;
        }
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        const ITERATIONS: u64 = 20_000_000;
        // The best of three, as a peak is what the machine can do, not what it did once.
        let best = (0..3)
            .map(|_| {
                let start = Instant::now();
                let handles: Vec<_> = (0..threads)
                    .map(|_| {
                        // SAFETY: the CPU has AVX2 and FMA, checked above.
                        std::thread::spawn(|| unsafe { fma_chains(ITERATIONS) })
                    })
                    .collect();
                let sum: f32 = handles.into_iter().map(|h| h.join().expect("the thread runs")).sum();
                std::hint::black_box(sum);
                start.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min);
        // Ten chains of 8 lanes, two operations per FMA.
        let flop = threads as f64 * ITERATIONS as f64 * f64::from(CHAINS as u32 * 8 * 2);
        Some((threads, flop / best))
    }
    #[cfg(not(target_arch = "x86_64"))]
    None
}

/// Independent chains of FMAs, enough of them to hide the instruction's latency.
const CHAINS: usize = 10;

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn fma_chains(iterations: u64) -> f32 {
    use std::arch::x86_64::*;
    let a = _mm256_set1_ps(0.999_999);
    let b = _mm256_set1_ps(1.0e-7);
    let mut acc = [_mm256_set1_ps(1.0); CHAINS];
    for _ in 0..iterations {
        for x in &mut acc {
            *x = _mm256_fmadd_ps(*x, a, b);
        }
    }
    let mut sum = _mm256_setzero_ps();
    for x in acc {
        sum = _mm256_add_ps(sum, x);
    }
    let mut lanes = [0.0f32; 8];
    // SAFETY: `lanes` holds the 8 floats that the store writes.
    unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), sum) };
    lanes.iter().sum()
}
