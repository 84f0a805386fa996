//! How a stage's binary runs: the command line, then the window, or a headless render to a PNG
//! when asked or when there is no display; every error ends as one line and an exit code.

use std::path::PathBuf;
use std::time::Instant;

use image::RgbaImage;

use crate::error::{Error, Result};
use crate::exercise::{self, Lesson};
use crate::gpu::{self, Gpu};
use crate::scene::Scene;
use crate::settings::{Method, RenderOptions};
use crate::stage::Stage;
use crate::tracer::{Rendered, Tracer};
use crate::{cli, generated, placement, png, window};

/// A stage's `main`: runs it and exits with 0, 1 (runtime error) or 2 (usage error).
pub fn run(stage: &Stage) -> ! {
    exit_on_error(stage.name, run_with_args(stage, std::env::args_os()))
}

/// Prints an error as one line and exits with its code.
pub fn exit_on_error(name: &str, result: Result<()>) -> ! {
    match result {
        Ok(()) => std::process::exit(0),
        // The check's "not yet" is a result, already said.
        Err(Error::NotYet) => std::process::exit(1),
        Err(e) => {
            eprintln!("{name}: error: {e}");
            std::process::exit(e.exit_code())
        }
    }
}

/// Runs a stage with these arguments (the program name first).
pub fn run_with_args<I, T>(stage: &Stage, args: I) -> Result<()>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    quiet_panics(stage.name);
    let Some(args) = cli::parse(stage, args)? else {
        return Ok(());
    };
    if args.print_shader {
        // The scene alone: its textures are not part of the text.
        let choice = stage
            .scene(&args.scene)
            .ok_or_else(|| Error::usage(format!("unknown scene {:?}", args.scene)))?;
        let scene = (choice.build)().with_sky(args.sky).placed(args.placement);
        let stack = generated::stack_size(stage.features(), &scene, args.render.max_depth);
        print!("{}", generated::shader_source(stage.modules, &scene, stack).source);
        return Ok(());
    }
    let lesson = match &args.exercise {
        Some(name) => Some(lesson_of(stage.name, name)?),
        None if args.hint => Some(lesson_of(stage.name, "")?),
        None => None,
    };
    if let (Some(lesson), true) = (lesson, args.hint) {
        println!("{}", lesson.exercise.next_hint()?);
        return Ok(());
    }
    // Refuse a bad output path before any work is done.
    for path in args.output.iter().chain(&args.hooks.screenshot) {
        png::check_writable(path)?;
    }
    if let Some(lesson) = lesson {
        println!("{}", lesson.exercise.prepare()?);
    }
    if let (Some(lesson), true) = (lesson, args.headless) {
        return headless_check(&lesson, args.output.as_deref());
    }
    if !args.headless {
        let mut options = args.window();
        if let Some(lesson) = lesson {
            options.watch = Some(window::WatchRequest {
                dir: exercise::dir(),
                only: Some(lesson),
            });
        }
        match window::run(stage, &options) {
            Err(window::WindowError::NoDisplay(why)) if args.watch => {
                return Err(Error::usage(format!(
                    "--watch needs a window, and there is no display ({why}); run it on a desktop, or drop --watch"
                )));
            }
            Err(window::WindowError::NoDisplay(why)) => {
                if let Some(lesson) = lesson {
                    eprintln!(
                        "{}: no display ({why}); checking the exercise headless instead",
                        stage.name
                    );
                    return headless_check(&lesson, args.output.as_deref());
                }
                eprintln!("{}: no display ({why}); writing a PNG instead", stage.name);
            }
            Err(window::WindowError::Failed(e)) => return Err(e),
            Ok(()) => return Ok(()),
        }
    }
    headless(stage, &args)
}

/// The stage's exercise called `name`, or for "" the first whose file does not exist or does
/// not pass.
pub fn lesson_of(stage: &str, name: &str) -> Result<Lesson> {
    let lessons: Vec<Lesson> = exercise::all().into_iter().filter(|l| l.stage == stage).collect();
    if name.is_empty() {
        return exercise::runner::first_not_passed(&lessons).map(|l| l.unwrap_or(lessons[lessons.len() - 1]));
    }
    lessons
        .iter()
        .find(|l| l.exercise.name == name)
        .copied()
        .ok_or_else(|| {
            let names: Vec<&str> = lessons.iter().map(|l| l.exercise.name).collect();
            Error::usage(format!(
                "'--exercise <NAME>': {stage} has no exercise {name:?}; its exercises are {}",
                names.join(", ")
            ))
        })
}

/// `--exercise --headless`: the learner's file checked in every setup, the verdict printed and,
/// where it fails in a setup, the learner's image, the course's and their difference written
/// beside the file; `output` gets the learner's image too. Ok only when it passes.
pub fn headless_check(lesson: &Lesson, output: Option<&std::path::Path>) -> Result<()> {
    let gpu = Gpu::headless()?;
    let start = Instant::now();
    let verdict = exercise::judge::Judge::new(&gpu).check_file(lesson)?;
    println!(
        "{}: {verdict} ({:.1} s on {})",
        lesson.exercise.name,
        start.elapsed().as_secs_f64(),
        gpu.describe()
    );
    exercise::runner::write_images(lesson.exercise, &verdict, output)?;
    if verdict.passes() { Ok(()) } else { Err(Error::NotYet) }
}

fn headless(stage: &Stage, args: &cli::Args) -> Result<()> {
    let (home, layers) = stage.load(&args.scene, args.texture.as_deref(), args.sky)?;
    let gpu = Gpu::headless()?;
    if let Some(note) = gpu.backend_note() {
        println!("{}: {note}", stage.name);
    }
    let mut tracer = Tracer::new(&gpu, stage.modules, home.placed(args.placement), &layers)?;
    let options = args.render;
    let edited = edited_modules(stage)?;
    if let Some(texts) = &edited {
        tracer.set_texts(texts.clone(), &options)?;
    }
    // A size over the device's limits is refused before anything is compiled.
    Tracer::check_size(&gpu, options.width, options.height)?;
    let bytes = Tracer::memory_needed(options.width, options.height);
    if bytes > BIG_RENDER_BYTES {
        println!(
            "{}: a {}x{} render needs about {:.1} GiB of memory",
            stage.name,
            options.width,
            options.height,
            bytes as f64 / f64::from(1u32 << 30)
        );
    }
    let (rendered, ms, compile_ms) = render(stage.name, &gpu, tracer, &options)?;
    let path = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(stage.default_output(&args.scene)));
    png::save(&rendered.image, &path)?;
    println!(
        "{}: wrote {} ({}x{}, {} method, {} ms on {} after {} ms compiling the shader, {})",
        stage.name,
        path.display(),
        options.width,
        options.height,
        options.method.name(),
        format_args!("{ms:.1}"),
        gpu.describe(),
        format_args!("{compile_ms:.0}"),
        rendered.rays
    );
    if !args.placement.is_home() {
        // The same render at home, as the render was made (the first tracer's memory given
        // back), to say what moving the scene changed; under the robust method, the lecture's too.
        let trace = |scene: Scene, options: &RenderOptions| -> Result<RgbaImage> {
            let mut tracer = Tracer::new(&gpu, stage.modules, scene, &layers)?;
            if let Some(texts) = &edited {
                tracer.set_texts(texts.clone(), options)?;
            }
            Ok(render(stage.name, &gpu, tracer, options)?.0.image)
        };
        let at_home = trace(home.clone(), &options)?;
        let mut line = placement::moved_line(&at_home, &rendered.image);
        if options.method == Method::Robust {
            let lecture = RenderOptions {
                method: Method::Lecture,
                ..options
            };
            let (lecture_home, lecture_here) = (
                trace(home.clone(), &lecture)?,
                trace(home.placed(args.placement), &lecture)?,
            );
            line += &placement::methods_line(
                placement::moved_pixels(&at_home, &rendered.image),
                placement::moved_pixels(&lecture_home, &lecture_here),
            );
        }
        println!("{}: at {}, {line}", stage.name, args.placement.describe());
    }
    Ok(())
}

/// With `RAYSTAGES_SHADERS` set, the modules' texts as they are in that folder (a module with no
/// file there is the course's), as `--watch` reads them: what a headless render traces, said in
/// one line. None without it: the modules built into the binary.
fn edited_modules(stage: &Stage) -> Result<Option<Vec<String>>> {
    if std::env::var_os("RAYSTAGES_SHADERS").is_none() {
        return Ok(None);
    }
    let dir = crate::paths::shaders();
    let mut read = Vec::new();
    let texts = stage
        .modules
        .iter()
        .map(|m| {
            let path = dir.join(format!("{}.wgsl", m.name));
            match std::fs::read_to_string(&path) {
                Ok(text) => {
                    if text != m.source {
                        read.push(m.name);
                    }
                    Ok(text)
                }
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(m.source.to_string()),
                Err(e) => Err(Error::runtime(format!(
                    "RAYSTAGES_SHADERS: cannot read {}: {e}",
                    path.display()
                ))),
            }
        })
        .collect::<Result<Vec<String>>>()?;
    println!(
        "{}: tracing the modules in {} (RAYSTAGES_SHADERS){}",
        stage.name,
        dir.display(),
        if read.is_empty() {
            ", all as the course's".to_string()
        } else {
            format!("; edited: {}", read.join(", "))
        }
    );
    Ok(Some(texts))
}

/// A headless render: compiled first (its milliseconds apart), then traced whole or, when it
/// will take long, in bands of rows with a progress bar. The image, the ms it took to trace,
/// and the ms compiling. The tracer is dropped with its target.
fn render(name: &str, gpu: &Gpu, mut tracer: Tracer, options: &RenderOptions) -> Result<(Rendered, f64, f64)> {
    // Compiled first, so that the render time printed leaves the shader's compile out.
    let start = Instant::now();
    tracer.compile(gpu, options)?;
    let compile_ms = start.elapsed().as_secs_f64() * 1e3;
    let (plan, first_seconds) = plan(name, gpu, &mut tracer, options)?;
    let start = Instant::now();
    // The seconds of the first band of rows, where it is part of the image.
    let kept = match plan {
        Plan::Traced => first_seconds,
        Plan::Whole => {
            tracer.dispatch(gpu, options)?;
            0.0
        }
        Plan::Bands { first, rows } => {
            trace_in_bands(name, gpu, &mut tracer, options, first, rows)?;
            first_seconds
        }
    };
    let rendered = tracer.read_render(gpu)?;
    Ok((rendered, (start.elapsed().as_secs_f64() + kept) * 1e3, compile_ms))
}

/// Past this much memory a render says how much it needs before it starts.
const BIG_RENDER_BYTES: u64 = 1 << 30;

/// A render expected to take longer than this is traced in bands of rows, with a progress bar.
const LONG_RENDER_SECONDS: f64 = 1.0;

/// How long each band of a long render takes, about.
const BAND_SECONDS: f64 = 0.25;

/// What [`plan`] decided.
enum Plan {
    /// The first band was the whole image.
    Traced,
    /// Trace the whole image again, in one dispatch (the image is the same either way, since
    /// each pixel is traced alike).
    Whole,
    /// Trace rows `first..` in bands of `rows`; the first band is kept.
    Bands { first: u32, rows: u32 },
}

/// Times the render's first band of rows (after making the full-size image, so that its
/// allocation is not timed), to tell how long the whole will take, and returns what to do next
/// and the seconds the band took. A render that will take long goes in bands; then the pipeline
/// for the later bands (`BANDED`) is compiled before the render is timed.
fn plan(name: &str, gpu: &Gpu, tracer: &mut Tracer, options: &RenderOptions) -> Result<(Plan, f64)> {
    let height = options.height;
    let group = tracer.tuning().tile()[1].max(1);
    tracer.dispatch_rows(gpu, options, 0..0)?;
    let first = group.min(height);
    let start = Instant::now();
    tracer.dispatch_rows(gpu, options, 0..first)?;
    let seconds = start.elapsed().as_secs_f64();
    if first == height {
        return Ok((Plan::Traced, seconds));
    }
    let per_row = seconds / f64::from(first);
    let estimate = per_row * f64::from(height);
    if estimate < LONG_RENDER_SECONDS {
        return Ok((Plan::Whole, seconds));
    }
    // Rows differ in cost (the sky is cheap, glass is not), so this is a guess from the top.
    println!(
        "{name}: tracing {}x{} takes over a second (about {estimate:.0} s at the rate of its first rows); going in bands of rows",
        options.width, height
    );
    // One row of the next band compiles the later bands' pipeline; the band traces it again.
    tracer.dispatch_rows(gpu, options, first..first + 1)?;
    // Whole workgroups per band, so that no invocation traces a row of the next band.
    let rows = ((BAND_SECONDS / per_row.max(1e-9)) as u32).max(1).div_ceil(group) * group;
    Ok((Plan::Bands { first, rows }, seconds))
}

/// Traces rows `first..` in bands of `rows`, with a progress bar (on a terminal).
fn trace_in_bands(
    name: &str,
    gpu: &Gpu,
    tracer: &mut Tracer,
    options: &RenderOptions,
    first: u32,
    rows: u32,
) -> Result<()> {
    let height = options.height;
    let bar = indicatif::ProgressBar::new(u64::from(height));
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} rows, {elapsed}, about {eta} to go")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(name.to_string());
    bar.set_position(u64::from(first));
    let mut row = first;
    while row < height {
        let end = (row + rows).min(height);
        tracer.dispatch_rows(gpu, options, row..end)?;
        bar.set_position(u64::from(end));
        row = end;
    }
    bar.finish_and_clear();
    Ok(())
}

/// A panic is a bug, but even then the user sees one line, not a backtrace.
fn quiet_panics(name: &'static str) {
    std::panic::set_hook(Box::new(move |info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        eprintln!("{name}: internal error: {}", gpu::one_line(&what));
    }));
}
