//! Every ray stage's options, with their help, values and ranges, as `--help` prints them.

use std::path::PathBuf;

use clap::{Arg, ArgAction, Command, value_parser};

use super::MAX_FRAMES;
use crate::controls;
use crate::placement;
use crate::settings::{DEFAULT_THRESHOLD, MAX_DEPTH, MAX_SAMPLES, Method, sample_grid};
use crate::sky::Sky;
use crate::stage::Stage;

pub fn command(stage: &Stage) -> Command {
    let mut cmd = Command::new(stage.name)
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
        .arg(
            Arg::new("width")
                .long("width")
                .value_name("PIXELS")
                .help("Image width")
                .allow_negative_numbers(true)
                .value_parser(value_parser!(u32).range(1..))
                .default_value("512"),
        )
        .arg(
            Arg::new("height")
                .long("height")
                .value_name("PIXELS")
                .help("Image height")
                .allow_negative_numbers(true)
                .value_parser(value_parser!(u32).range(1..))
                .default_value("512"),
        )
        .arg(
            Arg::new("output")
                .long("output")
                .short('o')
                .value_name("FILE.png")
                .help(format!(
                    "Where to write the PNG [default: {}]",
                    stage.default_output(stage.scenes[0].name)
                ))
                .value_parser(value_parser!(PathBuf)),
        )
        .arg(
            Arg::new("headless")
                .long("headless")
                .help("Render once and write a PNG, with no window")
                .action(ArgAction::SetTrue),
        )
        .arg(
            Arg::new("print-shader")
                .long("print-shader")
                .help("Print the WGSL shader the stage traces with (the prelude Rust generates for the scene, then the modules) and exit")
                .action(ArgAction::SetTrue),
        )
        .arg(
            Arg::new("watch")
                .long("watch")
                .help(format!(
                    "In the window, trace the modules as they are in {} and again whenever one changes; a mistake is shown in the title and the last image stays",
                    crate::paths::shaders().display()
                ))
                .action(ArgAction::SetTrue)
                .conflicts_with("headless"),
        )
        .args(
            exercise_args(
                stage.name,
                "traces it as it is saved, and checks it against the course's in every setup; with --headless, checks \
                 it once, writes your image, the course's and their difference there,",
            )
            .map(|a| if a.get_id() == "exercise" { a.conflicts_with("watch") } else { a }),
        )
        .arg(
            Arg::new("method")
                .long("method")
                .value_name("METHOD")
                .help(
                    "lecture: the lecture's formulas, as in the course's images; robust: stable sphere roots, \
                     slabs without inf or NaN, ray offsets scaled to the hit point",
                )
                .value_parser(Method::ALL.map(Method::name))
                .default_value("lecture"),
        )
        .arg(
            Arg::new("samples")
                .long("samples")
                .value_name("N")
                .help(
                    "Antialiasing: N stratified, seeded rays per pixel, a square from 1 (the lecture's one ray) to 64",
                )
                .allow_negative_numbers(true)
                .value_parser(parse_samples)
                .default_value("1"),
        )
        .arg(
            Arg::new("converge")
                .long("converge")
                .value_name("N")
                .help(format!(
                    "In the window, with --samples 1: while nothing changes, trace the view again and show the mean, \
                     one more seeded, stratified sample per pixel each frame, up to N (1, the lecture's single ray, to {MAX_SAMPLES})"
                ))
                .allow_negative_numbers(true)
                .value_parser(value_parser!(u32).range(1..=i64::from(MAX_SAMPLES)))
                .default_value("64")
                .conflicts_with("headless"),
        )
        .arg(
            Arg::new("far")
                .long("far")
                .value_name("D")
                .help(
                    "Move the whole scene, camera and light too, D scene sizes from where the stage puts it, \
                     along a direction off the axes: the same picture, in bigger numbers, 0 to 1e7",
                )
                .allow_negative_numbers(true)
                .value_parser(placement::parse_far)
                .default_value("0"),
        )
        .arg(
            Arg::new("scale")
                .long("scale")
                .value_name("S")
                .help("Scale the whole scene by S about its centre: the same picture, in smaller or bigger numbers, 1e-4 to 1e4")
                .allow_negative_numbers(true)
                .value_parser(placement::parse_scale)
                .default_value("1"),
        )
        .arg(
            Arg::new("frames")
                .long("frames")
                .value_name("N")
                .help("Close the window after N frames (for tests)")
                .allow_negative_numbers(true)
                .value_parser(value_parser!(u64).range(1..=MAX_FRAMES))
                .hide_short_help(true),
        )
        .arg(
            Arg::new("screenshot")
                .long("screenshot")
                .value_name("FILE.png")
                .help("Save the window's last frame here when it closes, after --frames N or on Esc (for tests)")
                .value_parser(value_parser!(PathBuf))
                .hide_short_help(true),
        )
        .arg(
            Arg::new("resize")
                .long("resize")
                .value_name("WxH")
                .help("Resize the window to each of these sizes in turn, one per frame (for tests)")
                .value_parser(parse_size)
                .action(ArgAction::Append)
                .hide_short_help(true),
        );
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

/// `--exercise [NAME]` and `--hint`, for `stage`'s exercises; `checks` says how the check is made.
pub fn exercise_args(stage: &str, checks: &str) -> [Arg; 2] {
    let names: Vec<&str> = crate::exercise::all()
        .iter()
        .filter(|l| l.stage == stage)
        .map(|l| l.exercise.name)
        .collect();
    [
        Arg::new("exercise")
            .long("exercise")
            .value_name("NAME")
            .num_args(0..=1)
            .default_missing_value("")
            .help(format!(
                "Write one of this stage's functions yourself ({}; the first not passed when no NAME is given): copies \
                 its starting point into {} (never over your own file), {checks} and exits 0 when it passes, 1 otherwise",
                names.join(", "),
                crate::exercise::dir().display()
            )),
        Arg::new("hint")
            .long("hint")
            .help("Print the next hint for the exercise (--exercise NAME, or the first not passed), and exit")
            .action(ArgAction::SetTrue),
    ]
}
