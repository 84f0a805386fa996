//! The window: winit shows the compute texture through [`display`], and the keys and mouse
//! (the table of [`crate::controls`], which `--help` prints; [`input`] names winit's keys) move
//! the camera and the light and change the methods and the depth. The title shows the size,
//! the ms per frame, the rays per pixel and the check ([`crate::check`]). A frame is traced
//! when something changed, and then, while nothing does, one more sample of the same view a
//! frame, up to `--converge` ([`crate::progressive`]).

mod compare;
pub mod display;
mod exercise;
pub mod input;
mod state;
mod watch;

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;

use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::window::{Window, WindowId};

use self::display::Display;
use self::state::State;
use crate::check;
use crate::controls::{self, Action, Orbit};
use crate::error::{Error, Result};
use crate::gpu::{self, Gpu};
use crate::placement::Placement;
use crate::png;
use crate::scene::Scene;
use crate::scenes::Sky;
use crate::settings::{MAX_DEPTH, RenderOptions};
use crate::stage::Stage;
use crate::tracer::{self, Tracer};

pub enum WindowError {
    /// No display to open a window on: the caller writes a PNG instead.
    NoDisplay(String),
    Failed(Error),
}

impl From<Error> for WindowError {
    fn from(e: Error) -> Self {
        WindowError::Failed(e)
    }
}

/// What the window is asked to show and do (the command line's `Args::window` fills it in).
#[derive(Clone, Debug)]
pub struct WindowOptions {
    pub scene: String,
    /// An image in place of the scene's first texture.
    pub texture: Option<PathBuf>,
    /// The first frame's size, method, samples, depth and threshold.
    pub render: RenderOptions,
    /// Where the scene starts: `--far` and `--scale`.
    pub placement: Placement,
    /// The sky box's faces: `--sky`.
    pub sky: Sky,
    /// `--converge`: the most samples per pixel to average while nothing changes.
    pub converge: u32,
    /// `--watch` or `--exercise`: the modules to read from a folder and trace again when one changes.
    pub watch: Option<Watched>,
    /// Where S saves, numbered; the stage's default name when None.
    pub output: Option<PathBuf>,
    /// Test hook: close the window after this many frames.
    pub frames: Option<u64>,
    /// Test hook: save the last frame the window showed.
    pub screenshot: Option<PathBuf>,
    /// Test hook: resize the window to these sizes, one per frame, before the last frames.
    pub resize: Vec<(u32, u32)>,
}

/// A folder whose modules the window traces as they are saved.
#[derive(Clone, Debug)]
pub struct Watched {
    pub dir: PathBuf,
    /// Only this exercise's module is read from there, from the exercise's file (`--exercise`),
    /// and checked; every module, from `<module>.wgsl`, when None (`--watch`).
    pub only: Option<crate::exercise::Lesson>,
}

/// Opens the stage's window and runs until it is closed.
pub fn run(stage: &Stage, options: &WindowOptions) -> Result<(), WindowError> {
    // winit prefixes the reason with its source location; the reason is the last part.
    let event_loop = EventLoop::<Wake>::with_user_event().build().map_err(|e| {
        let message = gpu::one_line(&e.to_string());
        WindowError::NoDisplay(
            message
                .rsplit(": ")
                .next()
                .unwrap_or(&message)
                .trim_end_matches('.')
                .to_string(),
        )
    })?;
    // Only once there is a display: the headless fallback loads the scene itself.
    let (scene, layers) = stage.load(&options.scene, options.texture.as_deref(), options.sky)?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let mut app = App {
        stage,
        options,
        scene,
        layers,
        proxy: event_loop.create_proxy(),
        state: None,
        error: None,
        resizes: options.resize.iter().copied().collect(),
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| Error::runtime(format!("the window's event loop failed: {e}")))?;
    match app.error {
        Some(e) => Err(WindowError::Failed(e)),
        None => Ok(()),
    }
}

/// What wakes the event loop from elsewhere.
pub(super) enum Wake {
    /// A pipeline compiled on another thread, and how long that took (or why it failed).
    Compiled(Result<tracer::Compiled>, f64),
    /// A file in `shaders/` changed (`--watch`).
    ShadersChanged,
    /// The view at home's pipeline, for the far count, compiled for the home tracer of this
    /// epoch (a later one has other texts or layers, and takes no part of it).
    HomeCompiled(Result<tracer::Compiled>, u64),
    /// The exercise's check of the learner's last text.
    Checked(Result<crate::exercise::judge::Verdict>),
}

struct App<'a> {
    stage: &'a Stage,
    options: &'a WindowOptions,
    /// Wakes the event loop when a pipeline compiled on another thread is ready.
    proxy: EventLoopProxy<Wake>,
    scene: Scene,
    layers: Vec<image::RgbaImage>,
    state: Option<State>,
    error: Option<Error>,
    /// Test hook: sizes still to resize to.
    resizes: VecDeque<(u32, u32)>,
}

impl ApplicationHandler<Wake> for App<'_> {
    /// A pipeline compiled away from the loop: into the cache, and the frame traced with it.
    /// Or a module changed on disk: compiled, and traced if it compiles.
    fn user_event(&mut self, event_loop: &ActiveEventLoop, wake: Wake) {
        let Some(state) = self.state.as_mut() else {
            return;
        };
        let (compiled, ms) = match wake {
            Wake::Compiled(compiled, ms) => (compiled, ms),
            Wake::ShadersChanged => {
                state.reload(self.stage);
                return;
            }
            Wake::HomeCompiled(compiled, epoch) => {
                state.home_compiled(compiled, epoch);
                return;
            }
            Wake::Checked(verdict) => {
                state.exercise_checked(verdict);
                return;
            }
        };
        state.compiling = false;
        match compiled {
            Ok(compiled) => {
                state.tracer.add_compiled(compiled);
                // The options may have moved on while it compiled: then the next frame starts
                // the next compile, and this one's time is not the frame's.
                if state.tracer.is_compiled(&state.options) {
                    state.compile_ms = Some(ms);
                }
                state.dirty = true;
                state.window.request_redraw();
            }
            // Under --watch a module may compile with naga and still fail as a pipeline (an
            // override renamed, say): said like any other mistake, and the last image stays.
            Err(e) if state.watch.is_some() => {
                eprintln!("{}: {e}", self.stage.name);
                state.status = Some(e.to_string());
                state.show_title();
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.state.is_some() {
            return;
        }
        match self.open(event_loop) {
            Ok(mut state) => {
                if let Some(watched) = &self.options.watch
                    && let Err(e) = state.watch(self.stage, watched)
                {
                    return self.fail(event_loop, e);
                }
                state.window.request_redraw();
                self.state = Some(state);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let result = self.handle(event_loop, event);
        if let Err(e) = result {
            self.fail(event_loop, e);
        }
    }
}

impl App<'_> {
    fn fail(&mut self, event_loop: &ActiveEventLoop, e: Error) {
        self.error.get_or_insert(e);
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<State> {
        let attributes = Window::default_attributes()
            .with_title(self.stage.name)
            .with_inner_size(PhysicalSize::new(self.options.render.width, self.options.render.height));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| Error::runtime(format!("could not open a window: {e}")))?,
        );
        let instance = wgpu::Instance::new(gpu::instance_descriptor(Some(Box::new(
            event_loop.owned_display_handle(),
        )))?);
        let surface = instance
            .create_surface(Arc::clone(&window))
            .map_err(|e| Error::runtime(format!("could not draw into the window: {e}")))?;
        let gpu = pollster::block_on(Gpu::with_instance(instance, Some(&surface)))?;
        if let Some(note) = gpu.backend_note() {
            println!("{}: {note}", self.stage.name);
        }
        let caps = surface.get_capabilities(&gpu.adapter);
        // The image is stored as it is, with no gamma: show it that way, through a format that
        // is not sRGB-encoded, or it would look brighter than its PNG.
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| !f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| Error::runtime("the window's surface offers no format"))?;
        let size = window.inner_size();
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if caps.usages.contains(wgpu::TextureUsages::COPY_SRC) {
            // For --screenshot, which reads back exactly what was presented.
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let config = wgpu::SurfaceConfiguration {
            usage,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width,
            height: size.height,
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: wgpu::CompositeAlphaMode::Auto,
            view_formats: vec![],
        };
        if size.width > 0 && size.height > 0 {
            surface.configure(&gpu.device, &config);
        }
        let tracer = Tracer::new(
            &gpu,
            self.stage.modules,
            self.scene.placed(self.options.placement),
            &self.layers,
        )?;
        let lecture = self.lecture(&gpu);
        let display = Display::new(&gpu, format)?;
        let orbit = Orbit::for_scene(&self.scene);
        Ok(State {
            window,
            surface,
            config,
            gpu: Arc::new(gpu),
            proxy: self.proxy.clone(),
            compiling: false,
            compile_ms: None,
            tracer,
            display,
            options: RenderOptions {
                width: size.width,
                height: size.height,
                ..self.options.render
            },
            home: self.scene.clone(),
            layers: self.layers.clone(),
            placement: self.options.placement,
            sky: self.options.sky,
            home_tracer: None,
            home_compiling: false,
            home_epoch: 0,
            converge: self.options.converge,
            mean: None,
            averaged: None,
            orbit,
            home_orbit: orbit,
            drag_from: None,
            cursor: (0.0, 0.0),
            dirty: true,
            frames: 0,
            heading: format!("{} ({})", self.stage.name, self.stage.title),
            title: self.stage.name.to_string(),
            status: None,
            capture: self.options.screenshot.is_some(),
            captured: None,
            watch: None,
            lecture,
            check_line: String::new(),
            show_difference: false,
            checked: None,
            difference: None,
            exercise: None,
        })
    }

    /// What the check compares with, where the window shows the stage's own scene: its
    /// snapshot, read from the checkout (a missing one is said in one line, and the check is off).
    fn lecture(&self, gpu: &Gpu) -> Option<compare::Lecture> {
        if self.options.texture.is_some() {
            return None;
        }
        let name = check::snapshot_name(self.stage, &self.options.scene);
        let image = check::snapshot(&name)
            .inspect_err(|e| eprintln!("{}: {e}; the check is off", self.stage.name))
            .ok()?;
        Some(compare::Lecture {
            image,
            tolerance: check::tolerance(gpu, &name),
            options: check::snapshot_options(self.stage, &self.options.scene),
            light: self.scene.light,
        })
    }

    fn handle(&mut self, event_loop: &ActiveEventLoop, event: WindowEvent) -> Result<()> {
        let has_stack = self.stage.features().stack;
        let Some(state) = self.state.as_mut() else {
            return Ok(());
        };
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => state.resize(size),
            WindowEvent::RedrawRequested if state.draw()? => {
                state.frames += 1;
                self.after_frame(event_loop)?;
            }
            // A synthetic press is winit's for a key held as the window gains focus: a press
            // already acted on, or one that belongs to another window.
            WindowEvent::KeyboardInput {
                event, is_synthetic, ..
            } if event.state == ElementState::Pressed && !is_synthetic => {
                let has_sky = state.home.has_sky();
                let Some(action) = input::action(event.logical_key.as_ref(), has_stack, has_sky) else {
                    return Ok(());
                };
                match action {
                    Action::Quit => {
                        self.save_screenshot()?;
                        event_loop.exit();
                        return Ok(());
                    }
                    Action::Save => {
                        let base = self
                            .options
                            .output
                            .clone()
                            .unwrap_or_else(|| PathBuf::from(self.stage.default_output(&self.options.scene)));
                        state.save(self.stage.name, &base);
                        return Ok(());
                    }
                    Action::ResetView => {
                        state.reset_view();
                        if state.sky != Sky::Sea {
                            show_sky(self.stage, self.options, state, Sky::Sea)?;
                        }
                    }
                    Action::ToggleSky => {
                        let sky = state.sky.toggled();
                        show_sky(self.stage, self.options, state, sky)?;
                    }
                    Action::ToggleDifference if state.exercise.is_some() => {
                        state.flip_exercise(true);
                        return Ok(());
                    }
                    Action::ToggleDifference => {
                        state.toggle_difference();
                        return Ok(());
                    }
                    Action::FlipExercise => {
                        state.flip_exercise(false);
                        return Ok(());
                    }
                    Action::Hint => {
                        state.hint();
                        return Ok(());
                    }
                    Action::ToggleMethod => state.options.method = state.options.method.toggled(),
                    Action::Place(step) => state.placement = step.apply(state.placement),
                    Action::MoveLight(by) => state.home.light.position += by,
                    Action::Depth(by) => {
                        state.options.max_depth = state.options.max_depth.saturating_add_signed(by).clamp(1, MAX_DEPTH);
                        state.reguard();
                    }
                }
                state.changed()?;
            }
            WindowEvent::MouseInput {
                state: pressed,
                button: MouseButton::Left,
                ..
            } => {
                state.drag_from = (pressed == ElementState::Pressed).then_some(state.cursor);
            }
            WindowEvent::CursorMoved { position, .. } => {
                state.cursor = (position.x, position.y);
                if let Some((x, y)) = state.drag_from {
                    state.drag_from = Some(state.cursor);
                    state.orbit.drag(position.x - x, position.y - y);
                    state.changed()?;
                }
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => (p.y / controls::PIXELS_PER_LINE) as f32,
                };
                state.orbit.zoom(lines);
                state.changed()?;
            }
            _ => {}
        }
        Ok(())
    }

    /// The test hook: resize, screenshot and close after `--frames`.
    /// `--screenshot`: the last frame presented, saved when the window closes (after
    /// `--frames`, or on Esc).
    fn save_screenshot(&mut self) -> Result<()> {
        let (Some(path), Some(state)) = (&self.options.screenshot, self.state.as_mut()) else {
            return Ok(());
        };
        let image = state
            .captured
            .take()
            .ok_or_else(|| Error::runtime("no frame was presented"))?;
        png::save(&image, path)?;
        println!(
            "{}: saved the window's frame {} to {}",
            self.stage.name,
            state.frames,
            path.display()
        );
        Ok(())
    }

    fn after_frame(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let Some(state) = self.state.as_mut() else {
            return Ok(());
        };
        let Some(frames) = self.options.frames else {
            return Ok(());
        };
        // For a test driving the window from outside, which waits for each frame.
        println!(
            "{}: frame {} presented{}; {}; {}",
            self.stage.name,
            state.frames,
            if state.compiling { " while compiling" } else { "" },
            state.check_line,
            state.samples_line()
        );
        if let Some((w, h)) = self.resizes.pop_front() {
            if let Some(size) = state.window.request_inner_size(PhysicalSize::new(w, h)) {
                state.resize(size);
            }
        } else if state.frames >= frames {
            self.save_screenshot()?;
            event_loop.exit();
            return Ok(());
        }
        // Through the resizes, keep tracing, so that the count advances even if the window
        // manager ignores a resize. Without resizes the frames come from the window's own events
        // (an expose, a restore), which show the last image again.
        if !self.options.resize.is_empty() {
            state.dirty = true;
            state.window.request_redraw();
        }
        Ok(())
    }
}

/// L: the scene's sky box with `sky`'s faces, loaded as `--sky` loads them.
fn show_sky(stage: &Stage, options: &WindowOptions, state: &mut State, sky: Sky) -> Result<()> {
    let (scene, layers) = stage.load(&options.scene, options.texture.as_deref(), sky)?;
    state.set_sky(sky, scene.textures, layers)
}
