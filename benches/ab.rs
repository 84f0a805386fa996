//! `cargo bench --bench ab -- BEFORE AFTER CASE...`: two versions of the shaders timed side by
//! side in one process, renders alternating (and which goes first alternating too), so that the
//! machine's drift hits both alike. It also says whether the two images are equal.
//!
//! BEFORE and AFTER are each one of:
//! - `shipped`: the shaders built into this binary;
//! - a folder: every `DIR/NAME.wgsl` replaces the module `NAME` (e.g. `DIR/stack.wgsl` replaces
//!   `shaders/stack.wgsl`), the others are shipped ones;
//! - a git revision: every module as `git show REV:shaders/NAME.wgsl` has it. `C^ C` measures
//!   exactly what commit C changed in the shaders. The modules run on this checkout's framework
//!   (its prelude and uniform), so revisions from before the scene's objects and materials
//!   became constants of the prelude no longer compose; `cargo bench -p raystages-lab --bench versus` builds a
//!   whole revision, Rust side and all, and compares it with this one.
//!
//! A CASE is `stageN`, `stageN:SCENE` or `stageN:SCENE:DEPTH`. For each case it prints the
//! median, min and max render time of both (dispatch plus wait, 512 x 512 unless `AB_SIZE` says
//! otherwise, `AB_RUNS` renders each, default 15; `AB_METHOD=robust` for the robust methods) and
//! the median of the paired ratios after / before. For stable figures run it on one thread:
//! `LP_NUM_THREADS=1 cargo bench --bench ab -- C^ C stage7`.

mod common;

use std::time::Instant;

use common::{median_of_sorted, summarize};
use raystages::shader::Module;
use raystages::tracer::Tuning;
use raystages::{Gpu, Method, RenderOptions, Tracer};

/// Where a version of the shaders comes from.
enum Source {
    Shipped,
    Folder(String),
    Revision(String),
}

impl Source {
    fn parse(arg: &str) -> Source {
        if arg == "shipped" {
            Source::Shipped
        } else if std::path::Path::new(arg).is_dir() {
            Source::Folder(arg.to_string())
        } else {
            Source::Revision(arg.to_string())
        }
    }

    /// `modules` as this version has them.
    fn modules(&self, modules: &'static [Module]) -> &'static [Module] {
        common::replaced(modules, |m| match self {
            Source::Shipped => None,
            Source::Folder(dir) => std::fs::read_to_string(format!("{dir}/{}.wgsl", m.name)).ok(),
            Source::Revision(rev) => Some(without_prelude_constants(&git_show(rev, m.name))),
        })
    }
}

/// An older revision's module with its own copies of the constants that the framework now
/// prepends (`generated::wgsl_constants`) left out, since WGSL refuses a second declaration.
fn without_prelude_constants(source: &str) -> String {
    let prelude = raystages::generated::wgsl_constants();
    let declared = |line: &str| {
        line.strip_prefix("const ")
            .and_then(|rest| rest.split(':').next())
            .is_some_and(|name| prelude.contains(&format!("const {name}:")))
    };
    source
        .lines()
        .filter(|l| !declared(l))
        .map(|l| format!("{l}\n"))
        .collect()
}

fn git_show(rev: &str, module: &str) -> String {
    let object = format!("{rev}:shaders/{module}.wgsl");
    let out = std::process::Command::new("git")
        .args(["show", &object])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap_or_else(|e| panic!("git show {object}: {e}"));
    assert!(
        out.status.success(),
        "{rev} is neither `shipped`, a folder nor a revision with {object}: {}",
        String::from_utf8_lossy(&out.stderr).trim()
    );
    String::from_utf8(out.stdout).expect("WGSL is UTF-8")
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let [before, after, cases @ ..] = args.as_slice() else {
        println!("usage: cargo bench --bench ab -- BEFORE AFTER stageN[:SCENE[:DEPTH]]...");
        println!("BEFORE and AFTER: `shipped`, a folder of NAME.wgsl files, or a git revision");
        return;
    };
    let sources = [Source::parse(before), Source::parse(after)];
    let env = |name: &str, default: u32| std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    let runs = env("AB_RUNS", 15) as usize;
    let size = env("AB_SIZE", 512);
    let method = match std::env::var("AB_METHOD").as_deref() {
        Ok("robust") => Method::Robust,
        Ok("lecture") | Err(_) => Method::Lecture,
        Ok(other) => panic!("AB_METHOD={other}: use lecture or robust"),
    };
    let gpu = Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
    println!("adapter: {}", gpu.describe());
    for case in cases {
        let mut parts = case.split(':');
        let stage_name = parts.next().unwrap_or_default();
        let stage = raystages::stages::by_name(stage_name).unwrap_or_else(|| panic!("no stage {stage_name}"));
        let scene_name = parts.next();
        let choice = match scene_name {
            Some(name) => stage.scenes.iter().find(|c| c.name == name),
            None => stage.scenes.first(),
        }
        .unwrap_or_else(|| panic!("{case}: no such scene"));
        let depth = parts.next().map_or(choice.depth, |d| d.parse().expect("a depth"));
        let modules = sources.each_ref().map(|s| s.modules(stage.modules));
        let changed: Vec<&str> = modules[0]
            .iter()
            .zip(modules[1])
            .filter(|(a, b)| a.source != b.source)
            .map(|(a, _)| a.name)
            .collect();
        let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
        let tracer =
            |m, tuning| Tracer::with_tuning(&gpu, m, scene.clone(), &layers, tuning).unwrap_or_else(|e| panic!("{e}"));
        // A changed `main.wgsl` is not known to store every pixel, so its renders clear to pink
        // first, which the shipped one's skip (`Tracer::clears_to_pink`): then both clear, so that
        // the ratio is the shaders' alone.
        let clear = modules.iter().any(|&m| tracer(m, Tuning::default()).clears_to_pink());
        // Likewise wgpu's loop counters: the framework leaves them out of the modules it is built
        // with, not out of others, whose loops it cannot vouch for, so both get them then.
        let counters = modules.iter().any(|m| *m != stage.modules);
        let tuning = Tuning {
            always_clear: clear,
            loop_counters: counters,
            ..Tuning::default()
        };
        let mut tracers = modules.map(|m| tracer(m, tuning));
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
        let timed = options;
        for t in &mut tracers {
            t.count_rays(false);
        }
        for _ in 0..2 {
            for t in &mut tracers {
                t.dispatch(&gpu, &timed).unwrap_or_else(|e| panic!("{e}"));
            }
        }
        let mut times = [Vec::new(), Vec::new()];
        for run in 0..runs {
            // Before first on even runs, after first on odd ones.
            for k in [run % 2, 1 - run % 2] {
                let start = Instant::now();
                tracers[k].dispatch(&gpu, &timed).unwrap_or_else(|e| panic!("{e}"));
                times[k].push(start.elapsed());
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
            "{case} at {size}x{size}, depth {depth}, {} method; modules that differ: {}{}",
            method.name(),
            if changed.is_empty() {
                "none".to_string()
            } else {
                changed.join(", ")
            },
            match (clear, counters) {
                (true, true) => "; both clear to pink first and count their loops",
                (false, true) => "; both count their loops",
                (true, false) => "; both clear to pink first",
                (false, false) => "",
            }
        );
        println!(
            "  before  median {:8.2} ms (min {:.2}, max {:.2})",
            a.median, a.min, a.max
        );
        println!(
            "  after   median {:8.2} ms (min {:.2}, max {:.2})",
            b.median, b.min, b.max
        );
        println!(
            "  after / before, median of {runs} pairs: {:.3}; images {}",
            median_of_sorted(&ratios),
            if images[0] == images[1] { "equal" } else { "differ" }
        );
    }
}
