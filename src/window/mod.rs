//! The window: winit shows the compute texture through [`display`], and the keys and mouse
//! (the table of [`crate::controls`], which `--help` prints; [`input`] names winit's keys) move
//! the camera and the light and change the methods and the depth. The title shows the size,
//! the ms per frame, the rays per pixel and the check ([`crate::check`]). A frame is traced
//! when something changed, and then, while nothing does, one more sample of the same view a
//! frame, up to `--converge` ([`crate::progressive`]).

mod compare;
mod converge;
pub mod display;
mod exercise;
mod home;
pub mod input;
mod options;
mod screen;
mod state;
mod title;
mod view;
mod wake;
mod watch;

use std::collections::VecDeque;
use std::path::PathBuf;

use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::window::WindowId;

pub use self::options::WindowOptions;
use self::screen::Screen;
use self::state::State;
use self::wake::Wake;
pub use self::watch::WatchRequest;
use crate::controls::{self, Action};
use crate::error::{Error, Result};
use crate::gpu;
use crate::png;
use crate::scene::Scene;
use crate::settings::MAX_DEPTH;
use crate::sky::Sky;
use crate::stage::Stage;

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
        match wake {
            Wake::Compiled(compiled, ms) => match state.compiled(compiled, ms) {
                Ok(()) => {}
                // Under --watch a module may compile with naga and still fail as a pipeline (an
                // override renamed, say): said like any other mistake, and the last image stays.
                Err(e) if state.watch.is_some() => {
                    eprintln!("{}: {e}", self.stage.name);
                    state.say(e.to_string());
                }
                Err(e) => self.fail(event_loop, e),
            },
            Wake::ShadersChanged => state.reload(self.stage),
            Wake::HomeCompiled(compiled, epoch, part) => state.home_compiled(compiled, epoch, part),
            Wake::Checked(verdict) => state.exercise_checked(verdict),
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
                state.screen.window.request_redraw();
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
        let size = PhysicalSize::new(self.options.render.width, self.options.render.height);
        let opened = Screen::open(event_loop, self.stage.name, size)?;
        let scene = (self.scene.clone(), self.layers.clone());
        State::new(opened, self.proxy.clone(), self.stage, self.options, scene)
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
                state.hooks.frames += 1;
                self.after_frame(event_loop)?;
            }
            // A synthetic press is winit's for a key held as the window gains focus: a press
            // already acted on, or one that belongs to another window.
            WindowEvent::KeyboardInput {
                event, is_synthetic, ..
            } if event.state == ElementState::Pressed && !is_synthetic => {
                let has_sky = state.view.home.has_sky();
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
                        if state.view.sky != Sky::Sea {
                            show_sky(self.stage, self.options, state, Sky::Sea)?;
                        }
                    }
                    Action::ToggleSky => {
                        let sky = state.view.sky.toggled();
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
                    Action::Place(step) => state.view.placement = step.apply(state.view.placement),
                    Action::MoveLight(by) => state.view.home.light.position += by,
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
            } => state.view.press(pressed == ElementState::Pressed),
            WindowEvent::CursorMoved { position, .. } if state.view.cursor_moved(position.x, position.y) => {
                state.changed()?;
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => (p.y / controls::PIXELS_PER_LINE) as f32,
                };
                state.view.orbit.zoom(lines);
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
            .hooks
            .captured
            .take()
            .ok_or_else(|| Error::runtime("no frame was presented"))?;
        png::save(&image, path)?;
        println!(
            "{}: saved the window's frame {} to {}",
            self.stage.name,
            state.hooks.frames,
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
            state.hooks.frames,
            if state.compiling { " while compiling" } else { "" },
            state.check_line(),
            state.samples_line()
        );
        if let Some((w, h)) = self.resizes.pop_front() {
            if let Some(size) = state.screen.window.request_inner_size(PhysicalSize::new(w, h)) {
                state.resize(size);
            }
        } else if state.hooks.frames >= frames {
            self.save_screenshot()?;
            event_loop.exit();
            return Ok(());
        }
        // Through the resizes, keep tracing, so that the count advances even where the window
        // manager ignores a resize.
        if !self.options.resize.is_empty() {
            state.dirty = true;
            state.screen.window.request_redraw();
        }
        Ok(())
    }
}

/// L: the scene's sky box with `sky`'s faces, loaded as `--sky` loads them.
fn show_sky(stage: &Stage, options: &WindowOptions, state: &mut State, sky: Sky) -> Result<()> {
    let (scene, layers) = stage.load(&options.scene, options.texture.as_deref(), sky)?;
    state.set_sky(sky, scene.textures, layers)
}
