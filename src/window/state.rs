//! What one open window holds and does: its tracer and display, the frame it traces and shows
//! (and the samples it adds while nothing changes), the title, saving, and the pipelines
//! compiled off the loop. What it says of its image is `compare.rs`'s, `--watch` is `watch.rs`'s.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use winit::dpi::PhysicalSize;
use winit::event_loop::EventLoopProxy;
use winit::window::Window;

use super::Wake;
use super::compare::Lecture;
use super::display::Display;
use super::watch::Watching;
use crate::controls::Orbit;
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::placement::Placement;
use crate::png;
use crate::progressive::{self, Accumulator};
use crate::scene::Scene;
use crate::scenes::Sky;
use crate::settings::RenderOptions;
use crate::tracer::Tracer;

/// One open window.
pub(super) struct State {
    pub(super) window: Arc<Window>,
    pub(super) surface: wgpu::Surface<'static>,
    pub(super) config: wgpu::SurfaceConfiguration,
    /// Shared with the thread that compiles a new pipeline.
    pub(super) gpu: Arc<Gpu>,
    pub(super) proxy: EventLoopProxy<Wake>,
    /// A pipeline is being compiled on another thread; the window shows the last image.
    pub(super) compiling: bool,
    /// How long the last pipeline compiled off the loop took, for the next title.
    pub(super) compile_ms: Option<f64>,
    pub(super) tracer: Tracer,
    pub(super) display: Display,
    pub(super) options: RenderOptions,
    /// The scene as the stage made it, with the light as the arrow keys moved it: the scene at
    /// home, which [`State::placement`] puts elsewhere.
    pub(super) home: Scene,
    pub(super) layers: Vec<image::RgbaImage>,
    /// F, N, + and -: where the scene is traced.
    pub(super) placement: Placement,
    /// L: the sky box's faces.
    pub(super) sky: Sky,
    /// Away from home, the same view traced at home, to count the pixels that moving changed;
    /// its pipelines compile off the loop too, and a new tracer is a new epoch.
    pub(super) home_tracer: Option<Tracer>,
    pub(super) home_compiling: bool,
    pub(super) home_epoch: u64,
    /// `--converge`: the most samples per pixel the window averages while nothing changes.
    pub(super) converge: u32,
    /// The samples of this view so far, from its first frame on (with `--samples 1`).
    pub(super) mean: Option<Accumulator>,
    /// Their mean, as the display shows it, from the second sample on.
    pub(super) averaged: Option<wgpu::Texture>,
    pub(super) orbit: Orbit,
    pub(super) home_orbit: Orbit,
    pub(super) drag_from: Option<(f64, f64)>,
    pub(super) cursor: (f64, f64),
    /// Something changed since the last trace: the next frame traces again. A frame that is not
    /// dirty presents the last traced image again (after an expose, a restore or a cover).
    pub(super) dirty: bool,
    pub(super) frames: u64,
    /// "stage4 (shadows)", the title's start.
    pub(super) heading: String,
    /// The title after the last trace, and what the last save said, if anything.
    pub(super) title: String,
    pub(super) status: Option<String>,
    /// Test hook: keep a copy of each presented frame, for --screenshot.
    pub(super) capture: bool,
    pub(super) captured: Option<image::RgbaImage>,
    /// `--watch`: what watches `shaders/` (dropping it stops the watching), and the texts last
    /// read from there.
    pub(super) watch: Option<Watching>,
    /// What the check compares with; None where there is no lecture's image to check against.
    pub(super) lecture: Option<Lecture>,
    /// The check's line after the last trace.
    pub(super) check_line: String,
    /// D: the difference view is shown in place of the image.
    pub(super) show_difference: bool,
    /// The last image traced at the lecture's view, which D's difference view is made from.
    pub(super) checked: Option<image::RgbaImage>,
    /// The difference view, as the display shows it: made only while D shows it.
    pub(super) difference: Option<wgpu::Texture>,
    /// `--exercise`: the check of the learner's file, and what it shows.
    pub(super) exercise: Option<super::exercise::ExerciseCheck>,
}

impl State {
    pub(super) fn changed(&mut self) -> Result<()> {
        let scene = self.at_home();
        self.tracer.set_scene(scene.placed(self.placement))?;
        self.dirty = true;
        self.window.request_redraw();
        Ok(())
    }

    /// The scene as it is seen now, at home.
    pub(super) fn at_home(&self) -> Scene {
        let mut scene = self.home.clone();
        // At home the stage's own camera, bit for bit, which the lecture's image was made with.
        if self.orbit != self.home_orbit {
            scene.camera.world_from_camera = self.orbit.world_from_camera();
        }
        scene
    }

    pub(super) fn resize(&mut self, size: PhysicalSize<u32>) {
        // A minimised window is 0 x 0: nothing to configure or draw until it comes back.
        if size.width > 0 && size.height > 0 {
            self.config.width = size.width;
            self.config.height = size.height;
            self.surface.configure(&self.gpu.device, &self.config);
            self.options.width = size.width;
            self.options.height = size.height;
            self.dirty = true;
            self.window.request_redraw();
        }
    }

    /// Presents a frame: traced again if anything changed, else the last traced image again, so
    /// that an exposed, restored or uncovered window shows it rather than black. False if nothing
    /// was presented.
    pub(super) fn draw(&mut self) -> Result<bool> {
        if self.config.width == 0 || self.config.height == 0 {
            return Ok(false);
        }
        let mut retrace = self.dirty || self.tracer.output_view().is_none();
        // Nothing changed since the last frame: one more sample of the same view.
        let sample = !retrace && !self.compiling && self.wants_samples();
        // A new pipeline (another depth, method or sample count) compiles on another thread,
        // which can take seconds at the deepest stacks: meanwhile the last image stays.
        if retrace && self.tracer.output_view().is_some() && !self.tracer.is_compiled(&self.options) {
            self.compile_in_background();
            retrace = false;
        }
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => return Ok(false),
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.surface.configure(&self.gpu.device, &self.config);
                self.window.request_redraw();
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                self.surface = self
                    .gpu
                    .instance
                    .create_surface(Arc::clone(&self.window))
                    .map_err(|e| Error::runtime(format!("could not draw into the window again: {e}")))?;
                self.surface.configure(&self.gpu.device, &self.config);
                self.window.request_redraw();
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err(Error::runtime("the window's surface reported a validation error"));
            }
        };
        // A new pipeline (the first frame, another depth or method) is compiled at its first
        // dispatch: a tiny one first keeps that out of the frame time, and it is shown apart.
        // The first frame's pipeline is compiled here, with nothing to show before it.
        let compile_ms = if retrace && !self.tracer.is_compiled(&self.options) {
            let start = Instant::now();
            self.tracer.compile(&self.gpu, &self.options)?;
            Some(start.elapsed().as_secs_f64() * 1e3)
        } else {
            self.compile_ms.take()
        };
        if retrace {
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
            self.check_line = self.check()?;
            self.title = format!(
                "{}  {}x{}  {ms:.1} ms{}  {}  {}{}  |  {}",
                self.heading,
                self.options.width,
                self.options.height,
                compile_ms.map_or(String::new(), |c| format!(" (after {c:.0} ms compiling)")),
                self.options.method.name(),
                rays,
                if self.tracer.features().stack {
                    format!("  depth {}", self.options.max_depth)
                } else {
                    String::new()
                },
                self.check_line
            );
            // A mistake in the watched texts stays said until they compile.
            if self.watch.as_ref().is_none_or(|w| w.traced) {
                self.status = None;
            }
            // The samples start again: the first is the image just traced, read back when the
            // second is added.
            self.averaged = None;
            self.mean = None;
            self.show_title();
        } else if sample {
            self.trace_sample()?;
        }
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        let difference = self
            .exercise
            .as_ref()
            .and_then(|e| e.texture.as_ref())
            .or(self.difference.as_ref().filter(|_| self.show_difference))
            .map(|texture| texture.create_view(&wgpu::TextureViewDescriptor::default()));
        let averaged = self
            .averaged
            .as_ref()
            .map(|texture| texture.create_view(&wgpu::TextureViewDescriptor::default()));
        let image = match (&difference, &averaged) {
            (Some(view), _) | (None, Some(view)) => view,
            (None, None) => self.tracer.output_view().expect("a frame was traced"),
        };
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.display.draw(&self.gpu, &mut encoder, image, &view);
        self.gpu.queue.submit([encoder.finish()]);
        // Only what is read back needs the wait: a waiting present would also wait for a shader
        // compiling on the other thread.
        if self.capture {
            self.gpu.wait()?;
            self.captured = Some(self.screenshot(&frame.texture)?);
        }
        self.gpu.queue.present(frame);
        // A change waiting for its pipeline is still to be traced.
        self.dirty &= !retrace;
        // Not while a change waits for its pipeline, or a pipeline compiles: the next sample is
        // of the view after it.
        if !self.dirty && !self.compiling && self.wants_samples() {
            self.window.request_redraw();
        }
        Ok(true)
    }

    /// The view's next sample: its camera sheared to the sample's offset in every pixel
    /// (`progressive`), traced, and added to the mean, which the display then shows.
    fn trace_sample(&mut self) -> Result<()> {
        if self.mean.is_none() {
            self.mean = Some(Accumulator::new(&self.tracer.read_back(&self.gpu)?));
        }
        let n = self.mean.as_ref().map_or(1, Accumulator::samples);
        let view = self.tracer.scene().clone();
        let mut scene = view.clone();
        scene.camera.world_from_camera = progressive::jittered(
            view.camera.world_from_camera,
            progressive::offset(n),
            self.options.height,
        );
        self.tracer.set_scene(scene)?;
        // No ray counts: the title's are the first sample's.
        let traced = self
            .tracer
            .dispatch(&self.gpu, &self.options)
            .and_then(|()| self.tracer.read_back(&self.gpu));
        self.tracer.set_scene(view)?;
        let mean = self.mean.as_mut().expect("made above");
        mean.add(&traced?);
        let shown = mean.image();
        match &self.averaged {
            Some(texture) if (texture.width(), texture.height()) == shown.dimensions() => {
                write_image(&self.gpu, texture, &shown)
            }
            _ => self.averaged = Some(upload(&self.gpu, &shown, "the samples' mean")),
        }
        self.show_title();
        Ok(())
    }

    /// Whether the view is one the window converges, and holds fewer samples than `--converge`.
    fn wants_samples(&self) -> bool {
        self.options.samples == 1
            && self.tracer.output_view().is_some()
            && self.mean.as_ref().map_or(1, Accumulator::samples) < self.converge.min(crate::settings::MAX_SAMPLES)
    }

    /// "12 samples": how many the image shown holds.
    pub(super) fn samples_line(&self) -> String {
        let n = self.mean.as_ref().map_or(self.options.samples, Accumulator::samples);
        format!("{n} sample{}", if n == 1 { "" } else { "s" })
    }

    /// The image shown: the samples' mean, or the last one traced.
    fn shown(&self) -> Result<image::RgbaImage> {
        match &self.mean {
            Some(mean) if mean.samples() > 1 => Ok(mean.image()),
            _ => self.tracer.read_back(&self.gpu),
        }
    }

    /// Starts compiling the pipeline the current options need on another thread, unless one is
    /// being compiled already (the next frame after it starts the next one, if still needed).
    pub(super) fn compile_in_background(&mut self) {
        if self.compiling {
            return;
        }
        let Some(job) = self.tracer.compile_job(&self.options) else {
            return;
        };
        self.compiling = true;
        self.window
            .set_title(&format!("{}  |  compiling a new shader...", self.title));
        let (gpu, proxy) = (Arc::clone(&self.gpu), self.proxy.clone());
        std::thread::spawn(move || {
            let start = Instant::now();
            // A panic must still end the compile, or the window would wait for it for good.
            let compiled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job.run(&gpu)))
                .unwrap_or_else(|_| Err(Error::runtime("compiling the shader panicked")));
            let _ = proxy.send_event(Wake::Compiled(compiled, start.elapsed().as_secs_f64() * 1e3));
        });
    }

    /// Starts compiling the home tracer's pipeline for the current options on another thread,
    /// unless one is being compiled already.
    pub(super) fn compile_home_in_background(&mut self) {
        if self.home_compiling {
            return;
        }
        let Some(job) = self.home_tracer.as_ref().and_then(|t| t.compile_job(&self.options)) else {
            return;
        };
        self.home_compiling = true;
        let (gpu, proxy, epoch) = (Arc::clone(&self.gpu), self.proxy.clone(), self.home_epoch);
        std::thread::spawn(move || {
            let compiled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job.run(&gpu)))
                .unwrap_or_else(|_| Err(Error::runtime("compiling the shader panicked")));
            let _ = proxy.send_event(Wake::HomeCompiled(compiled, epoch));
        });
    }

    /// The home tracer's pipeline arrived: the next frame counts what moving changed.
    pub(super) fn home_compiled(&mut self, compiled: Result<crate::tracer::Compiled>, epoch: u64) {
        if epoch != self.home_epoch {
            return;
        }
        self.home_compiling = false;
        match (compiled, &mut self.home_tracer) {
            (Ok(compiled), Some(tracer)) => {
                tracer.add_compiled(compiled);
                self.dirty = true;
                self.window.request_redraw();
            }
            // Said, and tried again only when the view next changes.
            (Err(e), _) => {
                self.status = Some(format!("not compared with home: {e}"));
                self.show_title();
            }
            (Ok(_), None) => {}
        }
    }

    /// Drops the home tracer, and any pipeline still compiling for it.
    pub(super) fn forget_home(&mut self) {
        self.home_tracer = None;
        self.home_compiling = false;
        self.home_epoch += 1;
    }

    /// R: back to the lecture's view, where the check compares: its camera and place (and, where
    /// there is a lecture's image, its light, method, samples and depth); the window brings back
    /// the sea's sky.
    pub(super) fn reset_view(&mut self) {
        self.orbit = self.home_orbit;
        self.placement = Placement::HOME;
        if let Some(lecture) = &self.lecture {
            self.home.light = lecture.light;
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
        self.sky = sky;
        self.home.textures = textures;
        if let Some(home) = &mut self.home_tracer {
            home.set_layers(&self.gpu, &layers)?;
        }
        self.layers = layers;
        Ok(())
    }

    pub(super) fn show_title(&self) {
        let title = format!("{}  |  {}", self.title, self.samples_line());
        match &self.status {
            Some(status) => self.window.set_title(&format!("{title}  |  {status}")),
            None => self.window.set_title(&title),
        }
    }

    /// S: the last traced image to a fresh file named after `base` (`stage10-1.png`, then
    /// `stage10-2.png`, ...), said on the terminal and in the title. A failure is said the same
    /// way, and the window stays.
    pub(super) fn save(&mut self, name: &str, base: &std::path::Path) {
        let path = fresh_name(base);
        let saved = self.shown().and_then(|image| png::save(&image, &path));
        self.status = Some(match saved {
            Ok(()) => {
                println!("{name}: saved {}", path.display());
                format!("saved {}", path.display())
            }
            Err(e) => {
                eprintln!("{name}: could not save {}: {e}", path.display());
                format!("could not save {}: {e}", path.display())
            }
        });
        self.show_title();
    }

    /// The frame about to be presented, read back from the surface where it allows that, or
    /// else the traced texture it shows.
    pub(super) fn screenshot(&self, frame: &wgpu::Texture) -> Result<image::RgbaImage> {
        if !self.config.usage.contains(wgpu::TextureUsages::COPY_SRC) {
            return self.shown();
        }
        let mut image = self.gpu.read_texture(frame)?;
        if matches!(
            self.config.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for p in image.pixels_mut() {
                p.0.swap(0, 2);
            }
        }
        Ok(image)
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

/// `image` over the texture's texels, of its size.
fn write_image(gpu: &Gpu, texture: &wgpu::Texture, image: &image::RgbaImage) {
    gpu.queue.write_texture(
        texture.as_image_copy(),
        image.as_raw(),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(4 * image.width()),
            rows_per_image: None,
        },
        texture.size(),
    );
}

/// An image as a texture the display can show.
pub(super) fn upload(gpu: &Gpu, image: &image::RgbaImage, label: &str) -> wgpu::Texture {
    use wgpu::util::DeviceExt as _;
    gpu.device.create_texture_with_data(
        &gpu.queue,
        &wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width: image.width(),
                height: image.height(),
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: crate::tracer::FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        image.as_raw(),
    )
}
