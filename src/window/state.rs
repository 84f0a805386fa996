//! One open window: its parts, each owning its fields, and what ties them together: a frame
//! traced when something changed, the pipelines compiled off the loop, the keys' effects.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use winit::dpi::PhysicalSize;
use winit::event_loop::EventLoopProxy;

mod watching;

use super::compare::{Checker, Lecture};
use super::converge::Converge;
use super::exercise::ExerciseCheck;
use super::home::HomeCount;
use super::options::WindowOptions;
use super::screen::Screen;
use super::title::Title;
use super::view::View;
use super::wake::{Part, Wake, spawn_compile};
use super::watch::ActiveWatch;
use crate::error::Result;
use crate::gpu::Gpu;
use crate::placement::Placement;
use crate::png;
use crate::scene::Scene;
use crate::settings::RenderOptions;
use crate::sky::Sky;
use crate::stage::Stage;
use crate::tracer::{Compiled, Tracer};

/// What only the tests use: the frames presented, and a copy of the last, for `--screenshot`.
pub(super) struct TestHooks {
    pub(super) frames: u64,
    capture: bool,
    pub(super) captured: Option<image::RgbaImage>,
}

/// One open window.
pub(super) struct State {
    pub(super) screen: Screen,
    /// Shared with the threads that compile a new pipeline and check an exercise.
    pub(super) gpu: Arc<Gpu>,
    proxy: EventLoopProxy<Wake>,
    pub(super) tracer: Tracer,
    pub(super) options: RenderOptions,
    /// A pipeline is being compiled on another thread; the window shows the last image.
    pub(super) compiling: bool,
    pub(super) view: View,
    /// Something changed since the last trace: the next frame traces again. A frame that is not
    /// dirty presents the last traced image again (after an expose, a restore or a cover).
    pub(super) dirty: bool,
    title: Title,
    converge: Converge,
    home: HomeCount,
    checker: Checker,
    /// `--watch` or `--exercise`.
    pub(super) watch: Option<ActiveWatch>,
    /// `--exercise`: the check of the learner's file, and what it shows.
    pub(super) exercise: Option<ExerciseCheck>,
    pub(super) hooks: TestHooks,
}

impl State {
    /// The window's state for `scene` (its images `layers`) as `options` ask.
    pub(super) fn new(
        (screen, gpu): (Screen, Gpu),
        proxy: EventLoopProxy<Wake>,
        stage: &Stage,
        options: &WindowOptions,
        (scene, layers): (Scene, Vec<image::RgbaImage>),
    ) -> Result<State> {
        let tracer = Tracer::new(&gpu, stage.modules, scene.placed(options.placement), &layers)?;
        // The check is against the stage's own scene only.
        let lecture = options
            .texture
            .is_none()
            .then(|| Lecture::load(&gpu, stage, &options.scene, scene.light))
            .flatten();
        let (width, height) = screen.size();
        Ok(State {
            screen,
            gpu: Arc::new(gpu),
            proxy,
            tracer,
            options: RenderOptions {
                width,
                height,
                ..options.render
            },
            compiling: false,
            view: View::new(scene, layers, options.placement, options.sky),
            dirty: true,
            title: Title::new(stage.name, stage.title),
            converge: Converge::new(options.converge),
            home: HomeCount::new(),
            checker: Checker::new(lecture),
            watch: None,
            exercise: None,
            hooks: TestHooks {
                frames: 0,
                capture: options.screenshot.is_some(),
                captured: None,
            },
        })
    }

    pub(super) fn changed(&mut self) -> Result<()> {
        self.tracer.set_scene(self.view.placed())?;
        self.dirty = true;
        self.screen.window.request_redraw();
        Ok(())
    }

    pub(super) fn resize(&mut self, size: PhysicalSize<u32>) {
        if self.screen.resize(&self.gpu, size) {
            self.options.width = size.width;
            self.options.height = size.height;
            self.dirty = true;
            self.screen.window.request_redraw();
        }
    }

    /// Presents a frame: traced again if anything changed, else the last traced image again, so
    /// that an exposed, restored or uncovered window shows it rather than black. False if nothing
    /// was presented.
    pub(super) fn draw(&mut self) -> Result<bool> {
        let (width, height) = self.screen.size();
        if width == 0 || height == 0 {
            return Ok(false);
        }
        let mut retrace = self.dirty || self.tracer.output_view().is_none();
        // Nothing changed since the last frame: one more sample of the same view.
        let sample = !retrace && !self.compiling && self.converge.wants_more(&self.tracer, &self.options);
        // A new pipeline (another depth, method or sample count) compiles on another thread,
        // which can take seconds at the deepest stacks: meanwhile the last image stays.
        if retrace && self.tracer.output_view().is_some() && !self.tracer.is_compiled(&self.options) {
            self.compile_in_background();
            retrace = false;
        }
        let Some(frame) = self.screen.frame(&self.gpu)? else {
            return Ok(false);
        };
        // The first frame's pipeline is compiled here, with nothing to show before it, and its
        // time is shown apart from the frame's.
        let compile_ms = if retrace && !self.tracer.is_compiled(&self.options) {
            let start = Instant::now();
            self.tracer.compile(&self.gpu, &self.options)?;
            Some(start.elapsed().as_secs_f64() * 1e3)
        } else {
            self.title.compile_ms.take()
        };
        if retrace {
            self.trace(compile_ms)?;
        } else if sample {
            self.converge.add(&self.gpu, &mut self.tracer, &self.options)?;
            self.show_title();
        }
        let shown_texture = self
            .exercise
            .as_ref()
            .and_then(|e| e.texture.as_ref())
            .or(self.checker.shown())
            .or(self.converge.texture());
        let shown = shown_texture.map(|texture| texture.create_view(&wgpu::TextureViewDescriptor::default()));
        let image = shown
            .as_ref()
            .unwrap_or_else(|| self.tracer.output_view().expect("a frame was traced"));
        self.screen.draw(&self.gpu, image, &frame);
        // Only what is read back needs the wait: a waiting present would also wait for a shader
        // compiling on the other thread.
        if self.hooks.capture {
            self.gpu.wait()?;
            // Where the surface can't be read back (GL), the texture that was drawn to it.
            let captured = match (self.screen.screenshot(&self.gpu, &frame.texture)?, shown_texture) {
                (Some(image), _) => image,
                (None, Some(texture)) => self.gpu.read_texture(texture)?,
                (None, None) => self.tracer.read_back(&self.gpu)?,
            };
            self.hooks.captured = Some(captured);
        }
        self.gpu.queue.present(frame);
        // A change waiting for its pipeline is still to be traced.
        self.dirty &= !retrace;
        // Not while a change waits for its pipeline, or a pipeline compiles: the next sample is
        // of the view after it.
        if !self.dirty && !self.compiling && self.converge.wants_more(&self.tracer, &self.options) {
            self.screen.window.request_redraw();
        }
        Ok(true)
    }

    /// Traces the view, checks it and says so in the title.
    fn trace(&mut self, compile_ms: Option<f64>) -> Result<()> {
        let start = Instant::now();
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("trace") });
        self.tracer.encode(&self.gpu, &mut encoder, &self.options)?;
        self.gpu.queue.submit([encoder.finish()]);
        self.gpu.wait()?;
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let rays = self.tracer.read_rays(&self.gpu)?;
        self.checker.line = self.check()?;
        let measured = format!(
            "{}x{}  {ms:.1} ms{}  {}  {rays}{}",
            self.options.width,
            self.options.height,
            compile_ms.map_or(String::new(), |c| format!(" (after {c:.0} ms compiling)")),
            self.options.method.name(),
            if self.tracer.features().stack {
                format!("  depth {}", self.options.max_depth)
            } else {
                String::new()
            },
        );
        self.title.traced(&measured, &self.checker.line);
        // A mistake in the watched texts stays said until they compile.
        if self.watch.as_ref().is_none_or(|w| w.traced) {
            self.title.status = None;
        }
        self.converge.restart();
        self.show_title();
        Ok(())
    }

    /// The check's line for the image just traced: the exercise's, the count of what moving
    /// changed away from home, or the check against the lecture's image.
    fn check(&mut self) -> Result<String> {
        if !self.view.placement.is_home() {
            self.checker.forget();
            let counted = self
                .home
                .count(&self.gpu, &self.proxy, &self.tracer, &self.view, &self.options);
            // A failure to compare is said in the line; the window and its image stay.
            return Ok(counted.unwrap_or_else(|e| {
                self.home.forget();
                format!("{}: not compared with home ({e})", self.view.placement.describe())
            }));
        }
        // Under --exercise the check is the exercise's, in its own setups.
        if let Some(exercise) = &self.exercise {
            return Ok(exercise.line());
        }
        let untraced = self
            .watch
            .as_ref()
            .filter(|w| !w.traced)
            .map(|w| w.request.dir.as_path());
        self.checker
            .check(&self.gpu, &self.tracer, &self.view, &self.options, untraced)
    }

    /// Starts compiling the pipeline the current options need on another thread, unless one is
    /// being compiled already (the next frame after it starts the next one, if still needed).
    fn compile_in_background(&mut self) {
        if self.compiling {
            return;
        }
        let Some(job) = self.tracer.compile_job(&self.options) else {
            return;
        };
        self.compiling = true;
        self.title.show_compiling(&self.screen.window);
        spawn_compile(job, &self.gpu, &self.proxy, Wake::Compiled);
    }

    /// A pipeline compiled off the loop, taking `ms`: into the cache, and the frame traced with
    /// it.
    pub(super) fn compiled(&mut self, compiled: Result<Compiled>, ms: f64) -> Result<()> {
        self.compiling = false;
        self.tracer.add_compiled(compiled?);
        // The options may have moved on while it compiled: then the next frame starts the next
        // compile, and this one's time is not the frame's.
        if self.tracer.is_compiled(&self.options) {
            self.title.compile_ms = Some(ms);
        }
        self.dirty = true;
        self.screen.window.request_redraw();
        Ok(())
    }

    /// A pipeline of the count away from home arrived: the next frame counts what moving
    /// changed.
    pub(super) fn home_compiled(&mut self, compiled: Result<Compiled>, epoch: u64, part: Part) {
        match self.home.compiled(compiled, epoch, part) {
            Ok(true) => {
                self.dirty = true;
                self.screen.window.request_redraw();
            }
            Ok(false) => {}
            Err(e) => self.say(format!("not compared with home: {e}")),
        }
    }

    /// R: back to the lecture's view, where the check compares: its camera and place (and, where
    /// there is a lecture's image, its light, method, samples and depth).
    pub(super) fn reset_view(&mut self) {
        self.view.orbit = self.view.home_orbit;
        self.view.placement = Placement::HOME;
        if let Some(lecture) = &self.checker.lecture {
            self.view.home.light = lecture.light;
            self.options = RenderOptions {
                width: self.options.width,
                height: self.options.height,
                ..lecture.options
            };
        }
    }

    /// L: the sky box's other faces, `textures` the scene's images and `layers` them loaded.
    pub(super) fn set_sky(
        &mut self,
        sky: Sky,
        textures: Vec<&'static str>,
        layers: Vec<image::RgbaImage>,
    ) -> Result<()> {
        self.tracer.set_layers(&self.gpu, &layers)?;
        self.home.set_layers(&self.gpu, &layers)?;
        self.view.sky = sky;
        self.view.home.textures = textures;
        self.view.layers = layers;
        Ok(())
    }

    /// `status` in the title, until the next trace.
    pub(super) fn say(&mut self, status: String) {
        self.title.status = Some(status);
        self.show_title();
    }

    fn show_title(&self) {
        self.title.show(&self.screen.window, &self.samples_line());
    }

    /// "12 samples": how many the image shown holds.
    pub(super) fn samples_line(&self) -> String {
        self.converge.line(&self.options)
    }

    /// The check's line after the last trace.
    pub(super) fn check_line(&self) -> &str {
        &self.checker.line
    }

    /// The image shown: the samples' mean, or the last one traced.
    fn shown(&self) -> Result<image::RgbaImage> {
        self.converge.shown(&self.gpu, &self.tracer)
    }

    /// S: the image shown to a fresh file named after `base` (`stage10-1.png`, then
    /// `stage10-2.png`, ...), said on the terminal and in the title. A failure is said the same
    /// way, and the window stays.
    pub(super) fn save(&mut self, name: &str, base: &std::path::Path) {
        let path = fresh_name(base);
        let status = match self.shown().and_then(|image| png::save(&image, &path)) {
            Ok(()) => {
                println!("{name}: saved {}", path.display());
                format!("saved {}", path.display())
            }
            Err(e) => {
                eprintln!("{name}: could not save {}: {e}", path.display());
                format!("could not save {}: {e}", path.display())
            }
        };
        self.say(status);
    }

    /// D: the difference view in place of the image, or back.
    pub(super) fn toggle_difference(&mut self) {
        if let Some(status) = self.checker.toggle_difference(&self.gpu) {
            self.say(status);
        }
        self.screen.window.request_redraw();
    }
}

/// The first of `stem-1.png`, `stem-2.png`, ... beside `base` that does not exist yet, so that S
/// never overwrites a file.
pub(super) fn fresh_name(base: &std::path::Path) -> PathBuf {
    let stem = base
        .file_stem()
        .map_or_else(|| "image".into(), |s| s.to_string_lossy().into_owned());
    (1u64..)
        .map(|n| base.with_file_name(format!("{stem}-{n}.png")))
        .find(|p| !p.exists())
        .expect("a free name")
}
