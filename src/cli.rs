//! The command line every ray stage shares. The stage decides which of its knobs appear:
//! `--scene` where it has several scenes, `--depth` and `--threshold` where it has a ray stack,
//! `--texture` where its scene is textured.

use std::path::PathBuf;

use clap::{Arg, ArgAction, ArgMatches, Command, value_parser};

use crate::controls;
use crate::error::{Error, Result};
use crate::placement::{self, Placement};
use crate::scenes::Sky;
use crate::settings::{DEFAULT_THRESHOLD, MAX_DEPTH, MAX_SAMPLES, Method, RenderOptions, sample_grid};
use crate::stage::Stage;
use crate::window::{Watched, WindowOptions};
/// The largest `--frames` for the window's test hook.
pub const MAX_FRAMES: u64 = 100_000;

/// What the command line asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct Args {
    pub width: u32,
    pub height: u32,
    pub output: Option<PathBuf>,
    pub headless: bool,
    /// Print the composed shader and exit.
    pub print_shader: bool,
    pub scene: String,
    pub depth: u32,
    pub threshold: f32,
    pub method: Method,
    pub samples: u32,
    /// `--far` and `--scale`: where the scene is put.
    pub placement: Placement,
    /// `--sky`: the sky box's faces.
    pub sky: Sky,
    /// `--converge`: the most samples the window averages while nothing changes.
    pub converge: u32,
    pub texture: Option<PathBuf>,
    /// Read the modules from `shaders/` and reload them when one changes.
    pub watch: bool,
    /// Trace the stage's exercise, as the learner wrote it, and check it.
    pub exercise: bool,
    /// Test hook: close the window after this many frames.
    pub frames: Option<u64>,
    /// Test hook: save the last frame the window showed.
    pub screenshot: Option<PathBuf>,
    /// Test hook: resize the window to these sizes, one per frame, before the last frames.
    pub resize: Vec<(u32, u32)>,
}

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
        .arg(
            Arg::new("exercise")
                .long("exercise")
                .help(format!(
                    "Write this stage's new function yourself: copies its starting point into {} (never over your own file), \
                     traces it as it is saved, and checks the image against the lecture's; with --headless, prints the check \
                     and exits 0 when it matches, 1 otherwise",
                    crate::exercise::dir().display()
                ))
                .action(ArgAction::SetTrue)
                .conflicts_with("watch"),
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
                .help("Save the window's last frame here, with --frames (for tests)")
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

impl Args {
    /// What a render is asked for, as the tracer and the reference take it.
    pub fn render_options(&self) -> RenderOptions {
        RenderOptions {
            width: self.width,
            height: self.height,
            max_depth: self.depth,
            threshold: self.threshold,
            method: self.method,
            samples: self.samples,
        }
    }

    /// What the window is asked for.
    pub fn window(&self) -> WindowOptions {
        WindowOptions {
            scene: self.scene.clone(),
            texture: self.texture.clone(),
            render: self.render_options(),
            placement: self.placement,
            sky: self.sky,
            converge: self.converge,
            watch: self.watch.then(|| Watched {
                dir: crate::paths::shaders(),
                only: None,
            }),
            output: self.output.clone(),
            frames: self.frames,
            screenshot: self.screenshot.clone(),
            resize: self.resize.clone(),
        }
    }
}

/// Parses `args` (the program name first). `--help` and `--version` come back as `Ok(None)`
/// after printing; a mistake is one line, exit code 2.
pub fn parse<I, T>(stage: &Stage, args: I) -> Result<Option<Args>>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let Some(matched) = explained(command(stage), args, |e| elsewhere(stage, e))? else {
        return Ok(None);
    };
    let args = args_from(stage, &matched);
    if args.exercise && args.print_shader {
        return Err(Error::usage(
            "--print-shader prints the course's shader, and --exercise traces yours; drop one",
        ));
    }
    if args.exercise {
        let given = |id: &str| {
            matched.try_contains_id(id).unwrap_or(false)
                && matched.value_source(id) == Some(clap::parser::ValueSource::CommandLine)
        };
        if let Some(id) = [
            "width",
            "height",
            "method",
            "samples",
            "far",
            "scale",
            "sky",
            "scene",
            "depth",
            "threshold",
            "texture",
            "output",
        ]
        .into_iter()
        .find(|id| given(id))
        {
            return Err(Error::usage(format!(
                "--exercise checks the image at the lecture's view, which --{id} changes; drop --{id}"
            )));
        }
    }
    if args.sky != Sky::Sea && stage.scene(&args.scene).is_some_and(|c| !(c.build)().has_sky()) {
        let with: Vec<&str> = stage
            .scenes
            .iter()
            .filter(|c| (c.build)().has_sky())
            .map(|c| c.name)
            .collect();
        return Err(Error::usage(format!(
            "the {} scene's room is one colour, with no sky faces; --sky is for --scene {}",
            args.scene,
            with.join(" or ")
        )));
    }
    if args.headless && (args.frames.is_some() || args.screenshot.is_some() || !args.resize.is_empty()) {
        return Err(Error::usage(
            "--frames, --resize and --screenshot drive the window, and --headless opens none; drop one or the other",
        ));
    }
    if args.screenshot.is_some() && args.frames.is_none() {
        return Err(Error::usage(
            "--screenshot saves the window's frame after --frames N frames; give --frames too",
        ));
    }
    Ok(Some(args))
}

/// For an option that this stage lacks but others have, which stages take it.
fn elsewhere(stage: &Stage, e: &clap::Error) -> Option<String> {
    if e.kind() != clap::error::ErrorKind::UnknownArgument {
        return None;
    }
    let given = e.get(clap::error::ContextKind::InvalidArg)?.to_string();
    let option = given.split('=').next().unwrap_or(&given);
    let which = match option {
        "--texture" => {
            "the textured stages, 6 to 10 (texture.wgsl), take --texture; this stage's scene has no textures"
        }
        "--depth" | "--threshold" => {
            "only stage 10, which walks the ray tree with a stack, takes --depth and --threshold"
        }
        "--scene" => "only stage 10 has more than one scene",
        "--sky" => "stages 7 to 10, whose scenes have a sky box, take --sky",
        _ => return None,
    };
    Some(format!("{} has no {option}: {which} (see --help)", stage.name))
}

/// Runs clap: `Ok(None)` after printing `--help`; a mistake becomes one line, exit code 2.
pub fn matches<I, T>(command: Command, args: I) -> Result<Option<ArgMatches>>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    explained(command, args, |_| None)
}

/// [`matches`], with `explain` given the first say on a mistake.
fn explained<I, T>(
    command: Command,
    args: I,
    explain: impl Fn(&clap::Error) -> Option<String>,
) -> Result<Option<ArgMatches>>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    match command.try_get_matches_from(args) {
        Ok(m) => Ok(Some(m)),
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            Ok(None)
        }
        Err(e) => Err(Error::usage(explain(&e).unwrap_or_else(|| first_line(&e.to_string())))),
    }
}

fn args_from(stage: &Stage, m: &ArgMatches) -> Args {
    let get = |id: &str| m.try_get_one::<PathBuf>(id).ok().flatten().cloned();
    let scene = m
        .try_get_one::<String>("scene")
        .ok()
        .flatten()
        .map_or(stage.scenes[0].name, String::as_str);
    let choice = stage.scene(scene).unwrap_or(&stage.scenes[0]);
    Args {
        width: *m.get_one::<u32>("width").expect("has a default"),
        height: *m.get_one::<u32>("height").expect("has a default"),
        output: get("output"),
        headless: m.get_flag("headless"),
        print_shader: m.get_flag("print-shader"),
        watch: m.get_flag("watch"),
        exercise: m.get_flag("exercise"),
        scene: choice.name.to_string(),
        depth: m
            .try_get_one::<u32>("depth")
            .ok()
            .flatten()
            .copied()
            .unwrap_or(choice.depth),
        threshold: m
            .try_get_one::<f32>("threshold")
            .ok()
            .flatten()
            .copied()
            .unwrap_or(DEFAULT_THRESHOLD),
        method: Method::ALL
            .into_iter()
            .find(|method| m.get_one::<String>("method").is_some_and(|name| name == method.name()))
            .unwrap_or_default(),
        samples: *m.get_one::<u32>("samples").expect("has a default"),
        placement: Placement {
            far: *m.get_one::<f64>("far").expect("has a default"),
            scale: *m.get_one::<f64>("scale").expect("has a default"),
        },
        converge: *m.get_one::<u32>("converge").expect("has a default"),
        sky: Sky::ALL
            .into_iter()
            .find(|sky| {
                m.try_get_one::<String>("sky")
                    .ok()
                    .flatten()
                    .is_some_and(|name| name == sky.name())
            })
            .unwrap_or_default(),
        texture: get("texture"),
        frames: m.get_one::<u64>("frames").copied(),
        screenshot: get("screenshot"),
        resize: m
            .get_many::<(u32, u32)>("resize")
            .map(|v| v.copied().collect())
            .unwrap_or_default(),
    }
}

/// clap's messages end with usage lines and a pointer to --help; we keep the first line, and
/// the valid values where clap lists them, and say where help is.
fn first_line(message: &str) -> String {
    let line = message.lines().next().unwrap_or("invalid arguments").trim();
    let line = line.strip_prefix("error: ").unwrap_or(line);
    match message
        .lines()
        .map(str::trim)
        .find(|l| l.starts_with("[possible values:"))
    {
        Some(values) => format!("{line} {values} (see --help)"),
        None => format!("{line} (see --help)"),
    }
}
