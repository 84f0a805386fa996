//! How a stage's binary runs: the command line, then the window, or a headless render to a PNG
//! when asked or when there is no display; every error ends as one line and an exit code.

use std::path::PathBuf;
use std::time::Instant;

use crate::error::Result;
use crate::gpu::{self, Gpu};
use crate::settings::RenderOptions;
use crate::stage::Stage;
use crate::tracer::Tracer;
use crate::{cli, png, window};

/// A stage's `main`: runs it and exits with 0, 1 (runtime error) or 2 (usage error).
pub fn run(stage: &Stage) -> ! {
    exit_on_error(stage.name, run_with_args(stage, std::env::args_os()))
}

/// Prints an error as one line and exits with its code.
pub fn exit_on_error(name: &str, result: Result<()>) -> ! {
    match result {
        Ok(()) => std::process::exit(0),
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
    // Refuse a bad output path before any work is done.
    for path in args.output.iter().chain(&args.screenshot) {
        png::check_writable(path)?;
    }
    if !args.headless {
        match window::run(stage, &args) {
            Err(window::WindowError::NoDisplay(why)) => {
                eprintln!("{}: no display ({why}); writing a PNG instead", stage.name);
            }
            Err(window::WindowError::Failed(e)) => return Err(e),
            Ok(()) => return Ok(()),
        }
    }
    headless(stage, &args)
}

fn headless(stage: &Stage, args: &cli::Args) -> Result<()> {
    let (scene, layers) = stage.load(&args.scene, args.texture.as_deref())?;
    let gpu = Gpu::headless()?;
    if let Some(note) = gpu.backend_note() {
        println!("{}: {note}", stage.name);
    }
    let mut tracer = Tracer::new(&gpu, stage.modules, scene, &layers)?;
    let options = args.render_options();
    // A size over the device's limits is refused before anything is compiled.
    Tracer::check_size(&gpu, options.width, options.height)?;
    // The pipeline is made, and lavapipe compiles its shader, at the first dispatch: a 1 x 1
    // render first keeps that out of the render time printed (dispatch, wait and readback), and
    // it is printed on its own.
    let start = Instant::now();
    tracer.dispatch(
        &gpu,
        &RenderOptions {
            width: 1,
            height: 1,
            ..options
        },
    )?;
    let compile_ms = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    let rendered = tracer.render(&gpu, &options)?;
    let ms = start.elapsed().as_secs_f64() * 1e3;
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
