//! The command line every ray stage shares. The stage decides which of its knobs appear:
//! `--scene` where it has several scenes, `--depth` and `--threshold` where it has a ray stack,
//! `--texture` where its scene is textured. The options and their help are `command.rs`'s;
//! here, what they are read into, the checks across them, and the one-line mistakes.

mod command;

use std::path::PathBuf;

use clap::{ArgMatches, Command};

pub use self::command::{Options, command, explain_exercises};
use crate::error::{Error, Result};
use crate::placement::Placement;
use crate::settings::{DEFAULT_THRESHOLD, Method, RenderOptions};
use crate::sky::Sky;
use crate::stage::Stage;
use crate::window::{WatchRequest, WindowOptions};

/// The largest `--frames` for the window's test hook.
pub const MAX_FRAMES: u64 = 100_000;

/// What the command line asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct Args {
    /// The size, depth, threshold, method and samples of what is rendered.
    pub render: RenderOptions,
    pub output: Option<PathBuf>,
    pub headless: bool,
    /// Print the composed shader and exit.
    pub print_shader: bool,
    pub scene: String,
    /// `--far` and `--scale`: where the scene is put.
    pub placement: Placement,
    /// `--sky`: the sky box's faces.
    pub sky: Sky,
    /// `--converge`: the most samples the window averages while nothing changes.
    pub converge: u32,
    pub texture: Option<PathBuf>,
    /// Read the modules from `shaders/` and reload them when one changes.
    pub watch: bool,
    /// `--exercise [NAME]`: trace the exercise, as the learner wrote it, and check it; `Some("")`
    /// for the stage's first not passed.
    pub exercise: Option<String>,
    /// `--hint`: print the exercise's next hint.
    pub hint: bool,
    pub hooks: TestHooks,
}

/// The window's hooks, for tests.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TestHooks {
    /// Close the window after this many frames.
    pub frames: Option<u64>,
    /// Save the last frame the window showed.
    pub screenshot: Option<PathBuf>,
    /// Resize the window to these sizes, one per frame, before the last frames.
    pub resize: Vec<(u32, u32)>,
}

impl Args {
    /// What the window is asked for.
    pub fn window(&self) -> WindowOptions {
        WindowOptions {
            scene: self.scene.clone(),
            texture: self.texture.clone(),
            render: self.render,
            placement: self.placement,
            sky: self.sky,
            converge: self.converge,
            watch: self.watch.then(|| WatchRequest {
                dir: crate::paths::shaders(),
                only: None,
            }),
            output: self.output.clone(),
            frames: self.hooks.frames,
            screenshot: self.hooks.screenshot.clone(),
            resize: self.hooks.resize.clone(),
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
    if args.exercise.is_some() && args.print_shader {
        return Err(Error::usage(
            "--print-shader prints the course's shader, and --exercise traces yours; drop one",
        ));
    }
    if args.hint && args.print_shader {
        return Err(Error::usage(
            "--print-shader prints the course's shader, and --hint an exercise's hint; drop one",
        ));
    }
    if args.exercise.is_some() || args.hint {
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
        ]
        .into_iter()
        .find(|id| given(id))
        {
            return Err(Error::usage(if args.hint && args.exercise.is_none() {
                format!("--hint prints an exercise's hint, which --{id} does not change; drop --{id}")
            } else {
                format!("--exercise checks your function in the course's own setups, which --{id} changes; drop --{id}")
            }));
        }
    }
    if args.sky != Sky::Sea && stage.scene(&args.scene).is_some_and(|c| !c.has_sky()) {
        let with: Vec<&str> = stage.scenes.iter().filter(|c| c.has_sky()).map(|c| c.name).collect();
        return Err(Error::usage(format!(
            "the {} scene's room is one colour, with no sky faces; --sky is for --scene {}",
            args.scene,
            with.join(" or ")
        )));
    }
    let hooks = &args.hooks;
    if args.headless && (hooks.frames.is_some() || hooks.screenshot.is_some() || !hooks.resize.is_empty()) {
        return Err(Error::usage(
            "--frames, --resize and --screenshot drive the window, and --headless opens none; drop one or the other",
        ));
    }
    if hooks.screenshot.is_some() && hooks.frames.is_none() {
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
    use clap::FromArgMatches as _;
    let o = Options::from_arg_matches(m).expect("the options every stage has");
    // The knobs only some stages have: absent where the stage lacks them.
    let scene = m
        .try_get_one::<String>("scene")
        .ok()
        .flatten()
        .map_or(stage.scenes[0].name, String::as_str);
    let choice = stage.scene(scene).unwrap_or(&stage.scenes[0]);
    let depth = m.try_get_one::<u32>("depth").ok().flatten().copied();
    let threshold = m.try_get_one::<f32>("threshold").ok().flatten().copied();
    let sky = m.try_get_one::<String>("sky").ok().flatten();
    let render = RenderOptions {
        width: o.render.width,
        height: o.render.height,
        max_depth: depth.unwrap_or(choice.depth),
        threshold: threshold.unwrap_or(DEFAULT_THRESHOLD),
        method: Method::ALL
            .into_iter()
            .find(|method| o.render.method == method.name())
            .unwrap_or_default(),
        samples: o.render.samples,
    };
    Args {
        render,
        output: o.output.output,
        headless: o.output.headless,
        print_shader: o.output.print_shader,
        watch: o.window.watch,
        exercise: o.exercise.exercise,
        hint: o.exercise.hint,
        scene: choice.name.to_string(),
        placement: Placement {
            far: o.render.far,
            scale: o.render.scale,
        },
        converge: o.window.converge,
        sky: Sky::ALL
            .into_iter()
            .find(|s| sky.is_some_and(|name| name == s.name()))
            .unwrap_or_default(),
        texture: m.try_get_one::<PathBuf>("texture").ok().flatten().cloned(),
        hooks: TestHooks {
            frames: o.hooks.frames,
            screenshot: o.hooks.screenshot,
            resize: o.hooks.resize,
        },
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
