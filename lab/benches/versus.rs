//! `cargo bench -p raystages-lab --bench versus -- A B [CASE...]`: two builds of raystages timed side by side,
//! Rust and shaders together (the `ab` bench swaps shaders only). A and B are each `this` (the
//! build of this checkout) or a git revision, and may end in `@gl` or `@vulkan` to pick the
//! backend (`WGPU_BACKEND`): `REV this` measures everything since commit REV, `this this@gl`
//! the GL backend against Vulkan.
//!
//! A revision is exported with `git archive` to `target/versus/HASH/src` and built there, with
//! one target folder for all revisions, `target/versus/target`, so that only the first build
//! compiles the dependencies (minutes), and its executable is copied to `target/versus/HASH`,
//! so that a revision already built starts at once. Each build then runs as a child
//! process of this one: this same file, compiled against that revision's library. The parent
//! asks the two in turn for one render each (which goes first alternates), so the machine's
//! drift hits both alike, and the other child waits idle meanwhile.
//!
//! A CASE is `stageN`, `stageN:SCENE` or `stageN:SCENE:DEPTH`; with none, every stage and scene.
//! `--size WxH` (default 512x512), `--runs N` (default 15), `--method robust`. A render is the
//! time of `Tracer::dispatch` with rays not counted: the uniform write, the pink clear, the
//! dispatch and the wait, as in the other speed benchmarks. It prints, for each case, both medians
//! and the median of the paired ratios B / A, and whether the two images are equal (a render with
//! rays counted, hashed), and writes `target/bench/versus.csv`.

mod common;
#[path = "versus/compat.rs"]
mod compat;

use std::fmt::Write as _;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

use common::RAY_STAGES;
use raystages::{Gpu, Method, RenderOptions, Tracer};

const USAGE: &str = "usage: cargo bench -p raystages-lab --bench versus -- A B [stageN[:SCENE[:DEPTH]]...] [--size WxH] [--runs N] [--method lecture|robust]
A and B: `this` (this checkout) or a git revision, optionally ending in @gl or @vulkan";

/// The compat module of revisions from before `Tuning`, when `count_rays` was a render option
/// (`KNOBS_COMPAT` is that of the revisions with `GpuKnobs`).
const KNOBS_COMPAT: &str = "use raystages::{RenderOptions, Tracer};

pub fn timed(tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    tracer.gpu_knobs.count_rays = false;
    options
}

pub fn counted(tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    tracer.gpu_knobs.count_rays = true;
    options
}
";

const OLD_COMPAT: &str = "use raystages::{RenderOptions, Tracer};

pub fn timed(_tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    RenderOptions { count_rays: false, ..options }
}

pub fn counted(_tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    RenderOptions { count_rays: true, ..options }
}
";

fn main() {
    // `cargo bench` adds `--bench`.
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    if args.first().map(String::as_str) == Some("--child") {
        child();
        return;
    }
    let plan = Plan::parse(&args).unwrap_or_else(|e| {
        eprintln!("versus: {e}\n{USAGE}");
        std::process::exit(2);
    });
    if let Err(e) = compare(&plan) {
        eprintln!("versus: {e}");
        std::process::exit(1);
    }
}

/// What the command line asks for.
struct Plan {
    builds: [BuildArg; 2],
    cases: Vec<Case>,
    width: u32,
    height: u32,
    runs: usize,
    method: String,
}

struct BuildArg {
    /// `this` or a revision.
    source: String,
    /// `WGPU_BACKEND` for its child, if given.
    backend: Option<String>,
}

impl BuildArg {
    fn label(&self) -> String {
        match &self.backend {
            Some(b) => format!("{}@{b}", self.source),
            None => self.source.clone(),
        }
    }
}

struct Case {
    stage: &'static str,
    scene: &'static str,
    depth: u32,
}

impl Plan {
    fn parse(args: &[String]) -> Result<Plan, String> {
        let mut words = Vec::new();
        let (mut width, mut height, mut runs, mut method) = (512, 512, 15, "lecture".to_string());
        let mut it = args.iter();
        while let Some(arg) = it.next() {
            let mut value = |name: &str| it.next().cloned().ok_or(format!("{name} needs a value"));
            match arg.as_str() {
                "--size" => {
                    let v = value("--size")?;
                    let parsed = v
                        .split_once('x')
                        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)));
                    match parsed {
                        Some((w, h)) if w > 0 && h > 0 => (width, height) = (w, h),
                        _ => return Err(format!("--size {v}: give WIDTHxHEIGHT, such as 1280x720")),
                    }
                }
                "--runs" => {
                    let v = value("--runs")?;
                    runs = v
                        .parse()
                        .ok()
                        .filter(|&n: &usize| n > 0)
                        .ok_or(format!("--runs {v}: give a whole number of renders, at least 1"))?;
                }
                "--method" => {
                    method = value("--method")?;
                    if method != "lecture" && method != "robust" {
                        return Err(format!("--method {method}: use lecture or robust"));
                    }
                }
                "-h" | "--help" => return Err("the arguments".to_string()),
                flag if flag.starts_with('-') => return Err(format!("{flag} is not an option")),
                word => words.push(word.to_string()),
            }
        }
        if words.len() < 2 {
            return Err("give the two builds to compare".to_string());
        }
        let build = |word: &str| {
            let (source, backend) = match word.split_once('@') {
                Some((s, b)) => (s, Some(b.to_string())),
                None => (word, None),
            };
            if let Some(b) = &backend
                && b != "gl"
                && b != "vulkan"
            {
                return Err(format!("{word}: the backend after @ is gl or vulkan"));
            }
            Ok(BuildArg {
                source: source.to_string(),
                backend,
            })
        };
        let builds = [build(&words[0])?, build(&words[1])?];
        let mut cases = Vec::new();
        for word in &words[2..] {
            cases.push(Case::parse(word)?);
        }
        if cases.is_empty() {
            for stage in RAY_STAGES {
                for choice in stage.scenes {
                    cases.push(Case {
                        stage: stage.name,
                        scene: choice.name,
                        depth: choice.depth,
                    });
                }
            }
        }
        Ok(Plan {
            builds,
            cases,
            width,
            height,
            runs,
            method,
        })
    }
}

impl Case {
    fn parse(word: &str) -> Result<Case, String> {
        let mut parts = word.split(':');
        let name = parts.next().unwrap_or_default();
        let stage = RAY_STAGES
            .iter()
            .find(|s| s.name == name)
            .ok_or(format!("{word}: there is no ray stage {name}; use stage2 ... stage10"))?;
        let choice = match parts.next() {
            Some(scene) => stage.scenes.iter().find(|c| c.name == scene),
            None => stage.scenes.first(),
        }
        .ok_or(format!("{word}: {name} has no such scene"))?;
        let depth = match parts.next() {
            Some(d) => d
                .parse()
                .map_err(|_| format!("{word}: the depth {d} is not a number"))?,
            None => choice.depth,
        };
        Ok(Case {
            stage: stage.name,
            scene: choice.name,
            depth,
        })
    }

    fn label(&self) -> String {
        format!("{}:{}:{}", self.stage, self.scene, self.depth)
    }
}

/// A running timing child.
struct Worker {
    process: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
    label: String,
}

impl Worker {
    fn start(exe: &Path, arg: &BuildArg) -> Result<Worker, String> {
        let mut command = Command::new(exe);
        command.arg("--child").stdin(Stdio::piped()).stdout(Stdio::piped());
        if let Some(backend) = &arg.backend {
            command.env("WGPU_BACKEND", backend);
        }
        let mut process = command
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
        let input = process.stdin.take().expect("piped");
        let output = BufReader::new(process.stdout.take().expect("piped"));
        let mut worker = Worker {
            process,
            input,
            output,
            label: arg.label(),
        };
        let adapter = worker.ask("adapter")?;
        println!("{}: {adapter}", worker.label);
        Ok(worker)
    }

    /// Sends one request and returns the answer, or the child's error.
    fn ask(&mut self, request: &str) -> Result<String, String> {
        writeln!(self.input, "{request}")
            .and_then(|()| self.input.flush())
            .map_err(|e| format!("{}: the child has gone ({e})", self.label))?;
        let mut line = String::new();
        self.output
            .read_line(&mut line)
            .map_err(|e| format!("{}: {e}", self.label))?;
        let line = line.trim_end();
        match line.split_once(' ') {
            Some(("ok", answer)) => Ok(answer.to_string()),
            Some(("error", why)) => Err(format!("{}: {why}", self.label)),
            _ if line.is_empty() => Err(format!("{}: the child ended without answering {request:?}", self.label)),
            _ => Err(format!("{}: unexpected answer {line:?}", self.label)),
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

fn compare(plan: &Plan) -> Result<(), String> {
    let mut exes = Vec::new();
    for arg in &plan.builds {
        exes.push(if arg.source == "this" {
            std::env::current_exe().map_err(|e| e.to_string())?
        } else {
            build_revision(&arg.source)?
        });
    }
    let mut workers = [
        Worker::start(&exes[0], &plan.builds[0])?,
        Worker::start(&exes[1], &plan.builds[1])?,
    ];
    let [a, b] = [&plan.builds[0], &plan.builds[1]].map(BuildArg::label);
    println!(
        "{}x{}, {} method, {} renders each, interleaved; ratio = {b} / {a}, the median of the paired ratios",
        plan.width, plan.height, plan.method, plan.runs
    );
    println!(
        "{:<22} {:>11} {:>11} {:>8}  images",
        "case",
        format!("{a}, ms"),
        format!("{b}, ms"),
        "ratio"
    );
    let mut csv = String::from(
        "case,width,height,method,a,b,a_median_ms,a_min_ms,a_max_ms,b_median_ms,b_min_ms,b_max_ms,ratio_median,images\n",
    );
    for case in &plan.cases {
        let request = format!(
            "case {} {} {} {} {} {}",
            case.stage, case.scene, case.depth, plan.width, plan.height, plan.method
        );
        let hashes = match (workers[0].ask(&request), workers[1].ask(&request)) {
            (Ok(x), Ok(y)) => [x, y],
            (Err(e), _) | (_, Err(e)) => {
                println!("{:<22} skipped: {e}", case.label());
                continue;
            }
        };
        let mut times = [Vec::new(), Vec::new()];
        let mut timing = || -> Result<(), String> {
            for run in 0..plan.runs {
                for k in [run % 2, 1 - run % 2] {
                    let ms: f64 = workers[k]
                        .ask("time")?
                        .parse()
                        .map_err(|_| format!("{}: a time that is not a number", workers[k].label))?;
                    times[k].push(ms);
                }
            }
            Ok(())
        };
        // A render that fails skips its case; the cases done so far still reach the CSV.
        if let Err(e) = timing() {
            println!("{:<22} skipped: {e}", case.label());
            continue;
        }
        let mut ratios: Vec<f64> = times[1].iter().zip(&times[0]).map(|(y, x)| y / x).collect();
        let [sa, sb] = times.map(|mut t| {
            t.sort_by(f64::total_cmp);
            (common::median_of_sorted(&t), t[0], t[t.len() - 1])
        });
        ratios.sort_by(f64::total_cmp);
        let ratio = common::median_of_sorted(&ratios);
        let images = if hashes[0] == hashes[1] { "equal" } else { "differ" };
        println!(
            "{:<22} {:>11.2} {:>11.2} {:>8.3}  {images}",
            case.label(),
            sa.0,
            sb.0,
            ratio
        );
        let _ = writeln!(
            csv,
            "{},{},{},{},{a},{b},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{ratio:.4},{images}",
            case.label(),
            plan.width,
            plan.height,
            plan.method,
            sa.0,
            sa.1,
            sa.2,
            sb.0,
            sb.1,
            sb.2
        );
    }
    let path = common::out_dir().join("versus.csv");
    std::fs::write(&path, csv).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

/// Builds this file against revision `rev` (once) and returns the executable.
fn build_revision(rev: &str) -> Result<PathBuf, String> {
    // Not `raystages_lab::root()`: an older revision builds this file against a lab without it.
    let repo = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let hash = run(Command::new("git")
        .args(["rev-parse", "--short=7", &format!("{rev}^{{commit}}")])
        .current_dir(repo))
    .map_err(|e| format!("{rev} is not `this` or a git revision here ({e})"))?;
    let root = repo.join("target/versus").join(hash.trim());
    let src = root.join("src");
    // This revision's executable, copied out of the shared target folder: there every
    // revision's has the same name (cargo names a workspace's own package by its path within
    // the workspace, the same in every export), so the next revision built overwrites it. The
    // name also carries this file's text, the protocol it speaks.
    let exe = root.join(format!("versus-{:016x}", protocol_hash()));
    if exe.exists() {
        return Ok(exe);
    }
    if !src.join("Cargo.toml").exists() {
        std::fs::create_dir_all(&src).map_err(|e| e.to_string())?;
        let mut archive = Command::new("git")
            .args(["archive", "--format=tar", hash.trim()])
            .current_dir(repo)
            .stdout(Stdio::piped())
            .spawn()
            .map_err(|e| format!("git archive: {e}"))?;
        let tar = Command::new("tar")
            .arg("-x")
            .current_dir(&src)
            .stdin(archive.stdout.take().expect("piped"))
            .status()
            .map_err(|e| format!("tar: {e}"))?;
        let git = archive.wait().map_err(|e| e.to_string())?;
        if !tar.success() || !git.success() {
            let _ = std::fs::remove_dir_all(&src);
            return Err(format!("could not export {rev} to {}", src.display()));
        }
    }
    // This file and its compat module, as today's protocol; the library is the revision's.
    let benches = src.join("benches");
    std::fs::create_dir_all(benches.join("versus")).map_err(|e| e.to_string())?;
    let tracer: String = ["src/tracer/mod.rs", "framework/tracer.rs"]
        .iter()
        .filter_map(|f| std::fs::read_to_string(src.join(f)).ok())
        .collect();
    let compat = if tracer.contains("pub fn count_rays(") {
        include_str!("versus/compat.rs")
    } else if tracer.contains("pub gpu_knobs") {
        KNOBS_COMPAT
    } else {
        OLD_COMPAT
    };
    write_if_changed(&benches.join("versus.rs"), include_str!("versus.rs"))?;
    write_if_changed(&benches.join("versus/compat.rs"), compat)?;
    let manifest = src.join("Cargo.toml");
    let toml = std::fs::read_to_string(&manifest).map_err(|e| e.to_string())?;
    if !toml.contains("name = \"versus\"") {
        write_if_changed(
            &manifest,
            &format!("{toml}\n[[bench]]\nname = \"versus\"\nharness = false\n"),
        )?;
    }
    // `git archive` dates every file at its commit, which may be older than the last build in
    // the shared folder, and cargo would then take that build for this one's: date them now.
    touch_all(&src).map_err(|e| format!("dating {}: {e}", src.display()))?;
    println!("building {rev} ({}) in {}", hash.trim(), root.display());
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let out = Command::new(cargo)
        .args([
            "bench",
            "--no-run",
            "--bench",
            "versus",
            "--message-format=json-render-diagnostics",
        ])
        .env("CARGO_TARGET_DIR", repo.join("target/versus/target"))
        .current_dir(&src)
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cargo: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{rev} did not build with this bench (above); its API may be too old"
        ));
    }
    // The last artifact message of the `versus` bench names its executable.
    let built = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| l.contains("\"name\":\"versus\""))
        .filter_map(|l| {
            l.split("\"executable\":\"")
                .nth(1)?
                .split('"')
                .next()
                .map(PathBuf::from)
        })
        .next_back()
        .ok_or_else(|| format!("cargo built {rev} but named no executable for the versus bench"))?;
    // Copied beside it and then renamed, so that an interrupted copy is never taken for a build.
    let partial = exe.with_extension("partial");
    std::fs::copy(&built, &partial)
        .map_err(|e| format!("copying {} to {}: {e}", built.display(), partial.display()))?;
    std::fs::rename(&partial, &exe).map_err(|e| format!("renaming {}: {e}", partial.display()))?;
    Ok(exe)
}

/// A hash of this file and its compat modules, which a child built from them speaks.
fn protocol_hash() -> u64 {
    use std::hash::{Hash, Hasher};
    // SipHash with fixed keys: the same text gives the same name in every run.
    let mut h = std::hash::DefaultHasher::new();
    (
        include_str!("versus.rs"),
        include_str!("versus/compat.rs"),
        KNOBS_COMPAT,
        OLD_COMPAT,
    )
        .hash(&mut h);
    h.finish()
}

/// Sets the modification time of every file under `dir` to now.
fn touch_all(dir: &Path) -> std::io::Result<()> {
    let now = std::time::SystemTime::now();
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            touch_all(&path)?;
        } else {
            std::fs::File::options().write(true).open(&path)?.set_modified(now)?;
        }
    }
    Ok(())
}

fn write_if_changed(path: &Path, text: &str) -> Result<(), String> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == text) {
        return Ok(());
    }
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn run(command: &mut Command) -> Result<String, String> {
    let out = command.output().map_err(|e| e.to_string())?;
    if out.status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        Err(String::from_utf8_lossy(&out.stderr).trim().to_string())
    }
}

/// The child: answers requests on stdin, one line each, `ok ...` or `error ...`.
fn child() {
    let gpu = match Gpu::headless() {
        Ok(gpu) => gpu,
        Err(e) => {
            println!("error {}", e.to_string().replace('\n', " "));
            return;
        }
    };
    let mut current: Option<(Tracer, RenderOptions)> = None;
    let stdin = std::io::stdin();
    for line in stdin.lock().lines() {
        let Ok(line) = line else { return };
        let words: Vec<&str> = line.split_whitespace().collect();
        let answer = match words.as_slice() {
            ["adapter"] => Ok(gpu.describe()),
            ["case", stage, scene, depth, width, height, method] => {
                load(&gpu, stage, scene, depth, width, height, method).map(|(tracer, options, hash)| {
                    current = Some((tracer, options));
                    hash
                })
            }
            ["time"] => match current.as_mut() {
                Some((tracer, options)) => {
                    let start = Instant::now();
                    tracer
                        .dispatch(&gpu, options)
                        .map(|()| format!("{:.6}", start.elapsed().as_secs_f64() * 1e3))
                        .map_err(|e| e.to_string())
                }
                None => Err("no case loaded".to_string()),
            },
            _ => Err(format!("unknown request {line:?}")),
        };
        let reply = match answer {
            Ok(a) => format!("ok {a}"),
            Err(e) => format!("error {}", e.replace('\n', " ")),
        };
        println!("{reply}");
        let _ = std::io::stdout().flush();
    }
}

/// Makes the tracer for a case, renders it once with rays counted (its image's hash is the
/// answer) and twice more untimed, and returns the options for the timed renders.
fn load(
    gpu: &Gpu,
    stage: &str,
    scene: &str,
    depth: &str,
    width: &str,
    height: &str,
    method: &str,
) -> Result<(Tracer, RenderOptions, String), String> {
    let stage = RAY_STAGES
        .iter()
        .find(|s| s.name == stage)
        .ok_or(format!("this build has no {stage}"))?;
    let choice = stage
        .scenes
        .iter()
        .find(|c| c.name == scene)
        .ok_or(format!("this build's {} has no scene {scene}", stage.name))?;
    let number = |s: &str| s.parse::<u32>().map_err(|e| format!("{s}: {e}"));
    let (scene, layers) = choice.load(None).map_err(|e| e.to_string())?;
    let mut tracer = Tracer::new(gpu, stage.modules, scene, &layers).map_err(|e| e.to_string())?;
    let options = RenderOptions {
        width: number(width)?,
        height: number(height)?,
        max_depth: number(depth)?,
        method: if method == "robust" {
            Method::Robust
        } else {
            Method::Lecture
        },
        ..RenderOptions::default()
    };
    let counted = compat::counted(&mut tracer, options);
    let image = tracer.render(gpu, &counted).map_err(|e| e.to_string())?.image;
    // FNV-1a over the pixels: equal images, equal hashes.
    let hash = image.as_raw().iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    let timed = compat::timed(&mut tracer, options);
    for _ in 0..2 {
        tracer.dispatch(gpu, &timed).map_err(|e| e.to_string())?;
    }
    Ok((tracer, timed, format!("{hash:016x}")))
}
