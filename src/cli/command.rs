//! Every ray stage's options, with their help, values and ranges, as `--help` prints them: the
//! ones every stage has, in groups (clap's derive), and the knobs only some stages have (a
//! second scene, the ray stack's, the sky's, a texture), added where the stage has them.

use std::path::PathBuf;

use clap::{Arg, Args, Command, CommandFactory, Parser, value_parser};

use super::MAX_FRAMES;
use crate::controls;
use crate::placement;
use crate::settings::{DEFAULT_THRESHOLD, MAX_DEPTH, MAX_SAMPLES, Method, sample_grid};
use crate::sky::Sky;
use crate::stage::Stage;

// The options every ray stage has (`command` gives them the stage's about).
#[derive(Parser, Debug)]
pub struct Options {
    #[command(flatten)]
    pub render: RenderArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub window: WindowArgs,
    #[command(flatten)]
    pub exercise: ExerciseArgs,
    #[command(flatten)]
    pub hooks: HookArgs,
}

// What to render. (A plain comment: clap takes a doc comment here for the command's about.)
#[derive(Args, Debug)]
#[command(next_help_heading = "What to render")]
pub struct RenderArgs {
    #[arg(long, value_name = "PIXELS", help = "Image width", default_value_t = 512,
          allow_negative_numbers = true, value_parser = value_parser!(u32).range(1..))]
    pub width: u32,
    #[arg(long, value_name = "PIXELS", help = "Image height", default_value_t = 512,
          allow_negative_numbers = true, value_parser = value_parser!(u32).range(1..))]
    pub height: u32,
    #[arg(long, value_name = "METHOD", default_value = "lecture", value_parser = Method::ALL.map(Method::name),
          help = "lecture: the lecture's formulas, as in the course's images; robust: stable sphere roots, \
                  slabs without inf or NaN, ray offsets scaled to the hit point")]
    pub method: String,
    #[arg(long, value_name = "N", default_value_t = 1, allow_negative_numbers = true, value_parser = parse_samples,
          help = "Antialiasing: N stratified, seeded rays per pixel, a square from 1 (the lecture's one ray) to 64")]
    pub samples: u32,
    #[arg(long, value_name = "D", default_value = "0", allow_negative_numbers = true, value_parser = placement::parse_far,
          help = "Move the whole scene, camera and light too, D scene sizes from where the stage puts it, \
                  along a direction off the axes: the same picture, in bigger numbers, 0 to 1e7")]
    pub far: f64,
    #[arg(long, value_name = "S", default_value = "1", allow_negative_numbers = true, value_parser = placement::parse_scale,
          help = "Scale the whole scene by S about its centre: the same picture, in smaller or bigger numbers, 1e-4 to 1e4")]
    pub scale: f64,
}

// Where the image goes.
#[derive(Args, Debug)]
#[command(next_help_heading = "Where the image goes")]
pub struct OutputArgs {
    /// Its help names the stage's default file ([`command`]).
    #[arg(long, short = 'o', value_name = "FILE.png")]
    pub output: Option<PathBuf>,
    #[arg(long, help = "Render once and write a PNG, with no window")]
    pub headless: bool,
    #[arg(
        long,
        help = "Print the WGSL shader the stage traces with (the prelude Rust generates for the scene, \
                        then the modules) and exit"
    )]
    pub print_shader: bool,
}

// The window.
#[derive(Args, Debug)]
#[command(next_help_heading = "The window")]
pub struct WindowArgs {
    /// Its help names the folder it reads ([`command`]).
    #[arg(long, conflicts_with = "headless")]
    pub watch: bool,
    #[arg(long, value_name = "N", default_value_t = 64, allow_negative_numbers = true, conflicts_with = "headless",
          value_parser = value_parser!(u32).range(1..=i64::from(MAX_SAMPLES)))]
    pub converge: u32,
}

// `--exercise [NAME]` and `--hint`: the stage's exercises (their help names them, `explain_exercises`).
#[derive(Args, Debug)]
#[command(next_help_heading = "The exercise")]
pub struct ExerciseArgs {
    #[arg(long, value_name = "NAME", num_args = 0..=1, default_missing_value = "")]
    pub exercise: Option<String>,
    #[arg(
        long,
        help = "Print the next hint for the exercise (--exercise NAME, or the first not passed), and exit"
    )]
    pub hint: bool,
}

// The window's hooks, for tests: left out of the short help.
#[derive(Args, Debug)]
#[command(next_help_heading = "For tests")]
pub struct HookArgs {
    #[arg(long, value_name = "N", hide_short_help = true, allow_negative_numbers = true,
          value_parser = value_parser!(u64).range(1..=MAX_FRAMES), help = "Close the window after N frames (for tests)")]
    pub frames: Option<u64>,
    #[arg(
        long,
        value_name = "FILE.png",
        hide_short_help = true,
        help = "Save the window's last frame here when it closes, after --frames N or on Esc (for tests)"
    )]
    pub screenshot: Option<PathBuf>,
    #[arg(long, value_name = "WxH", hide_short_help = true, value_parser = parse_size,
          help = "Resize the window to each of these sizes in turn, one per frame (for tests)")]
    pub resize: Vec<(u32, u32)>,
}

pub fn command(stage: &Stage) -> Command {
    let cmd = Options::command()
        .name(stage.name)
        .about(format!(
            "raystages {}: {} (the book's Program {})",
            stage.name, stage.title, stage.program
        ))
        .long_about(format!(
            "raystages {}: {} (the book's Program {}).\n\n\
             Opens a window showing the ray-traced image. With --headless, or when there is no display, \
             it writes a PNG instead and prints its path.\n\nIn the window:\n{}",
            stage.name,
            stage.title,
            stage.program,
            controls::keys_of(stage)
                .map(|k| format!("  {:<12} {}", k.keys, k.does))
                .collect::<Vec<_>>()
                .join("\n")
        ))
        // In place, so that each group keeps its place in --help.
        .mut_args(|a| match a.get_id().as_str() {
            "output" => a.help(format!(
                "Where to write the PNG [default: {}]",
                stage.default_output(stage.scenes[0].name)
            )),
            "watch" => a.help(format!(
                "In the window, trace the modules as they are in {} and again whenever one changes; a mistake is \
                 shown in the title and the last image stays",
                crate::paths::shaders().display()
            )),
            "converge" => a.help(format!(
                "In the window, with --samples 1: while nothing changes, trace the view again and show the mean, \
                 one more seeded, stratified sample per pixel each frame, up to N (1, the lecture's single ray, to {MAX_SAMPLES})"
            )),
            "exercise" => a.conflicts_with("watch"),
            _ => a,
        });
    let mut cmd = explain_exercises(
        cmd,
        stage.name,
        "traces it as it is saved, and checks it against the course's in every setup; with --headless, checks \
         it once, writes your image, the course's and their difference there,",
    )
    .next_help_heading("What to render");
    if stage.scenes.len() > 1 {
        let names: Vec<&'static str> = stage.scenes.iter().map(|s| s.name).collect();
        let help: Vec<String> = stage
            .scenes
            .iter()
            .map(|s| format!("{}: {}", s.name, s.about))
            .collect();
        cmd = cmd.arg(
            Arg::new("scene")
                .long("scene")
                .value_name("NAME")
                .help(format!("Which scene: {}", help.join("; ")))
                .value_parser(clap::builder::PossibleValuesParser::new(names))
                .default_value(stage.scenes[0].name),
        );
    }
    if stage.features().stack {
        cmd = cmd
            .arg(
                Arg::new("depth")
                    .long("depth")
                    .value_name("N")
                    .help(format!(
                        "Deepest ray of the tree, 1 (primary rays only) to {MAX_DEPTH} [default: the book's for the scene]"
                    ))
                    .allow_negative_numbers(true)
                    .value_parser(value_parser!(u32).range(1..=i64::from(MAX_DEPTH))),
            )
            .arg(
                Arg::new("threshold")
                    .long("threshold")
                    .value_name("WEIGHT")
                    .help(format!(
                        "Skip secondary rays whose weight in the pixel is at most this, 0 to 1 [default: {DEFAULT_THRESHOLD:.5}]"
                    ))
                    .allow_negative_numbers(true)
                    .value_parser(parse_threshold),
            );
    }
    if stage.has_sky() {
        cmd = cmd.arg(
            Arg::new("sky")
                .long("sky")
                .value_name("FACES")
                .help("The sky box's faces: sea, a sky over the sea; labelled, six faces of six colours, marked to show which way each runs")
                .value_parser(Sky::ALL.map(Sky::name))
                .default_value("sea"),
        );
    }
    if stage.features().textures {
        cmd = cmd.arg(
            Arg::new("texture")
                .long("texture")
                .value_name("IMAGE")
                .help("Use this image (PNG, JPEG, ...) in place of the scene's first texture")
                .value_parser(value_parser!(PathBuf)),
        );
    }
    cmd
}

/// `cmd` with `--exercise [NAME]` and `--hint` for `stage`'s exercises, added unless it has them;
/// `checks` says how the check is made.
pub fn explain_exercises(cmd: Command, stage: &str, checks: &str) -> Command {
    let cmd = if cmd.get_arguments().any(|a| a.get_id() == "exercise") {
        cmd
    } else {
        ExerciseArgs::augment_args(cmd)
    };
    let names: Vec<&str> = crate::exercise::all()
        .iter()
        .filter(|l| l.stage == stage)
        .map(|l| l.exercise.name)
        .collect();
    let help = format!(
        "Write one of this stage's functions yourself ({}; the first not passed when no NAME is given): copies its \
         starting point into {} (never over your own file), {checks} and exits 0 when it passes, 1 otherwise",
        names.join(", "),
        crate::exercise::dir().display()
    );
    cmd.mut_args(|a| {
        if a.get_id() == "exercise" {
            a.help(help.clone())
        } else {
            a
        }
    })
}

fn parse_samples(s: &str) -> std::result::Result<u32, String> {
    let n: u32 = s.parse().map_err(|_| format!("{s:?} is not a whole number"))?;
    let side = sample_grid(MAX_SAMPLES);
    let squares: Vec<String> = (1..=side).map(|k| (k * k).to_string()).collect();
    if !squares.contains(&n.to_string()) {
        return Err(format!("{n} is not one of {}", squares.join(", ")));
    }
    Ok(n)
}

fn parse_threshold(s: &str) -> std::result::Result<f32, String> {
    let t: f32 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if (0.0..=1.0).contains(&t) {
        Ok(t)
    } else {
        Err(format!("{s} is outside 0 to 1"))
    }
}

fn parse_size(s: &str) -> std::result::Result<(u32, u32), String> {
    let bad = || format!("{s:?} is not a size like 640x480");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    Ok((w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?))
}
