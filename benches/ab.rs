//! `cargo bench --bench ab -- DIR CASE...`: a shader change timed side by side with the shipped
//! shaders, in one process, renders alternating, so that the machine's drift hits both alike.
//!
//! Every `DIR/NAME.wgsl` replaces the module `NAME` (e.g. `DIR/stack.wgsl` replaces
//! `shaders/stack.wgsl`); the others stay as they are. A CASE is `stageN`, `stageN:SCENE` or
//! `stageN:SCENE:DEPTH`. For each case it prints the median, min and max render time of both
//! (dispatch plus wait, 512 x 512 unless `AB_SIZE` says otherwise, `AB_RUNS` renders each,
//! default 15; `AB_METHOD=robust` for the robust methods), the median of the paired ratios, and
//! whether the two images are equal. For stable figures run it on one thread:
//! `LP_NUM_THREADS=1 cargo bench --bench ab -- /tmp/v stage7`.

mod common;

use std::time::Instant;

use common::{RAY_STAGES, summarize};
use raystages::shader::Module;
use raystages::{Gpu, Method, RenderOptions, Tracer};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let Some((dir, cases)) = args.split_first() else {
        println!("usage: cargo bench --bench ab -- DIR stageN[:SCENE[:DEPTH]]...");
        return;
    };
    let env = |name: &str, default: u32| std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    let runs = env("AB_RUNS", 15) as usize;
    let size = env("AB_SIZE", 512);
    let method = match std::env::var("AB_METHOD").as_deref() {
        Ok("robust") => Method::Robust,
        Ok("lecture") | Err(_) => Method::Lecture,
        Ok(other) => panic!("AB_METHOD={other}: use lecture or robust"),
    };
    assert!(
        std::path::Path::new(dir).is_dir(),
        "{dir} is not a folder of .wgsl files"
    );
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    println!("adapter: {}", gpu.describe());
    for case in cases {
        let mut parts = case.split(':');
        let stage_name = parts.next().unwrap_or_default();
        let stage = RAY_STAGES
            .iter()
            .find(|s| s.name == stage_name)
            .unwrap_or_else(|| panic!("no stage {stage_name}"));
        let scene_name = parts.next();
        let choice = match scene_name {
            Some(name) => stage.scenes.iter().find(|c| c.name == name),
            None => stage.scenes.first(),
        }
        .unwrap_or_else(|| panic!("{case}: no such scene"));
        let depth = parts.next().map_or(choice.depth, |d| d.parse().expect("a depth"));
        let replaced: Vec<Module> = stage
            .modules
            .iter()
            .map(|m| match std::fs::read_to_string(format!("{dir}/{}.wgsl", m.name)) {
                // Leaked: a module's source is `&'static`, and this process is short.
                Ok(source) => Module {
                    name: m.name,
                    source: Box::leak(source.into_boxed_str()),
                },
                Err(_) => *m,
            })
            .collect();
        let changed: Vec<&str> = replaced
            .iter()
            .zip(stage.modules)
            .filter(|(a, b)| a.source != b.source)
            .map(|(a, _)| a.name)
            .collect();
        let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
        let modules: [&'static [Module]; 2] = [stage.modules, Box::leak(replaced.into_boxed_slice())];
        let mut tracers: Vec<Tracer> = modules
            .iter()
            .map(|m| Tracer::new(&gpu, m, scene.clone(), &layers).unwrap_or_else(|e| panic!("{e}")))
            .collect();
        let options = RenderOptions {
            width: size,
            height: size,
            max_depth: depth,
            method,
            ..RenderOptions::default()
        };
        let images: Vec<_> = tracers
            .iter_mut()
            .map(|t| t.render(&gpu, &options).unwrap_or_else(|e| panic!("{e}")).image)
            .collect();
        let timed = RenderOptions {
            count_rays: false,
            ..options
        };
        let mut times = [Vec::new(), Vec::new()];
        for _ in 0..2 {
            for t in &mut tracers {
                t.dispatch(&gpu, &timed).unwrap_or_else(|e| panic!("{e}"));
            }
        }
        for _ in 0..runs {
            for (t, samples) in tracers.iter_mut().zip(&mut times) {
                let start = Instant::now();
                t.dispatch(&gpu, &timed).unwrap_or_else(|e| panic!("{e}"));
                samples.push(start.elapsed());
            }
        }
        let [a, b] = [summarize(&times[0]), summarize(&times[1])];
        let mut ratios: Vec<f64> = times[1]
            .iter()
            .zip(&times[0])
            .map(|(b, a)| b.as_secs_f64() / a.as_secs_f64())
            .collect();
        ratios.sort_by(f64::total_cmp);
        println!(
            "{case} at {size}x{size}, depth {depth}, {} method, {} replaced:",
            method.name(),
            if changed.is_empty() {
                "nothing".to_string()
            } else {
                changed.join(", ")
            }
        );
        println!(
            "  shipped  median {:8.2} ms (min {:.2}, max {:.2})",
            a.median, a.min, a.max
        );
        println!(
            "  changed  median {:8.2} ms (min {:.2}, max {:.2})",
            b.median, b.min, b.max
        );
        println!(
            "  changed / shipped, median of {runs} pairs: {:.3}; images {}",
            ratios[ratios.len() / 2],
            if images[0] == images[1] { "equal" } else { "differ" }
        );
    }
}
