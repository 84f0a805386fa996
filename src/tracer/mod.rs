//! The compute ray tracer: a stage's shader and scene, traced into an image. [`Tracer::render`]
//! is the one call that the window, the headless run, the tests and the benchmarks all make.
//! Its rooms: the shader's pipelines ([`pipelines`]), the image and its readback ([`target`]),
//! the texture layers ([`layers`]); the shader's text is [`crate::generated`]'s.

mod layers;
mod pipelines;
mod stats;
mod target;
mod tuning;

use std::collections::HashMap;

use image::RgbaImage;

use crate::error::{Error, Result};
use crate::generated;
use crate::gpu::Gpu;
use crate::scene::{RenderParams, Scene, SceneUniform};
use crate::settings::{Method, RenderOptions, SEED};
use crate::shader::{self, Composed, Features, Module};

pub use crate::generated::MAX_ROWS_PER_INVOCATION;
pub use layers::{padded_layers, texture_layers};
use pipelines::PipelineKey;
pub use pipelines::{CompileJob, Compiled, FORMAT, binding, warm_up_size};
pub use stats::RayStats;
use target::Target;
pub use target::{PINK, encode_pink_clear};
pub use tuning::Tuning;

/// A finished render.
#[derive(Clone, Debug)]
pub struct Rendered {
    pub image: RgbaImage,
    pub rays: RayStats,
}

/// The pipeline-overridable constants that a whole-image render of `scene` with `options`
/// compiles the stage's shader with (`modules` say which knobs it has).
pub fn pipeline_constants(
    modules: &[Module],
    scene: &Scene,
    tuning: Tuning,
    options: &RenderOptions,
) -> Vec<(&'static str, f64)> {
    PipelineKey::new(Features::of(modules), scene, tuning, true, options, 0).constants()
}

/// The scene uniform for a dispatch with `options` whose first row is `first_row`.
pub fn uniform(scene: &Scene, options: &RenderOptions, first_row: u32) -> SceneUniform {
    scene.uniform(RenderParams {
        first_row,
        ..RenderParams::new(options.max_depth, options.threshold, SEED)
    })
}

pub struct Tracer {
    modules: &'static [Module],
    scene: Scene,
    features: Features,
    /// How the GPU runs each render: given when the tracer is made.
    tuning: Tuning,
    /// Record the rays traced per pixel (`COUNT_RAYS`); the speed benchmarks time renders without.
    count_rays: bool,
    bind_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    shaders: HashMap<(u32, Method), wgpu::ShaderModule>,
    pipelines: HashMap<PipelineKey, wgpu::ComputePipeline>,
    uniform: wgpu::Buffer,
    textures: wgpu::TextureView,
    sampler: wgpu::Sampler,
    target: Option<Target>,
    /// The modules' texts as `--watch` last read them, in the modules' order; None for the
    /// texts built into the binary.
    watched: Option<Vec<String>>,
    /// Counts the shader's changes (its texts or the scene's objects), so that a pipeline
    /// compiled from an older shader is not adopted.
    generation: u64,
}

impl Tracer {
    /// A tracer for one stage's shader and scene; `layers` are the scene's texture images.
    pub fn new(gpu: &Gpu, modules: &'static [Module], scene: Scene, layers: &[RgbaImage]) -> Result<Tracer> {
        Self::with_tuning(gpu, modules, scene, layers, Tuning::default())
    }

    /// A tracer that runs its renders as `tuning` says (the benchmarks' and some tests' way).
    pub fn with_tuning(
        gpu: &Gpu,
        modules: &'static [Module],
        scene: Scene,
        layers: &[RgbaImage],
        tuning: Tuning,
    ) -> Result<Tracer> {
        scene.check().map_err(Error::runtime)?;
        pipelines::check_rows(tuning.rows_per_invocation)?;
        let device = &gpu.device;
        let bind_layout = pipelines::bind_group_layout(gpu);
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("tracer"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("scene"),
            size: std::mem::size_of::<SceneUniform>() as u64,
            // Copy source for `uniform_bytes`, which shows what the last render traced with.
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let textures = layers::upload_layers(gpu, layers)?;
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("linear repeat"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            address_mode_w: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Ok(Tracer {
            modules,
            scene,
            features: Features::of(modules),
            tuning,
            count_rays: true,
            bind_layout,
            pipeline_layout,
            shaders: HashMap::new(),
            pipelines: HashMap::new(),
            uniform,
            textures,
            sampler,
            target: None,
            watched: None,
            generation: 0,
        })
    }

    /// How the tracer runs its renders.
    pub fn tuning(&self) -> Tuning {
        self.tuning
    }

    /// Whether the renders from now on record the rays traced per pixel (on unless turned off):
    /// the speed benchmarks count the rays in one render and time others without.
    pub fn count_rays(&mut self, on: bool) {
        self.count_rays = on;
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Replaces the scene. A moved camera or light are uniform values; a scene whose prelude
    /// differs (other objects or materials) is another shader, compiled at the next render.
    pub fn set_scene(&mut self, scene: Scene) -> Result<()> {
        scene.check().map_err(Error::runtime)?;
        if !self.scene.same_objects(&scene) {
            self.shaders.clear();
            self.pipelines.clear();
            self.generation += 1;
        }
        self.scene = scene;
        Ok(())
    }

    /// The rendered texture, for the window to show.
    pub fn output_view(&self) -> Option<&wgpu::TextureView> {
        self.target.as_ref().map(|t| &t.view)
    }

    /// The whole shader for `stack_size` waiting rays by `method`, from the modules' current
    /// texts.
    pub(super) fn source(&self, stack_size: u32, method: Method) -> Composed {
        let scene = self.scene_for(method);
        let prelude = generated::prelude(self.modules, &scene, stack_size, self.tuning.rows_per_invocation);
        let composed = match &self.watched {
            // Texts that are the modules' own, as `--watch` reads them before any edit, make the
            // program's own shader, without the loop counters an edited one gets.
            Some(texts) if !self.modules.iter().zip(texts).all(|(m, t)| m.source == t) => shader::compose_texts(
                &prelude,
                self.modules.iter().zip(texts).map(|(m, t)| (m.name, t.as_str())),
            ),
            _ => shader::compose(&prelude, self.modules),
        };
        if self.tuning.loop_counters {
            composed.with_loop_counters()
        } else {
            composed
        }
    }

    /// Whether the tracer's shader gets wgpu's loop counters: when a text differs from its
    /// module's (`--watch` after an edit), or with [`Tuning::loop_counters`].
    pub fn loop_counters(&self) -> bool {
        !self.source(1, Method::Lecture).loops_end()
    }

    /// New texture layers, as many and of the size the scene's were (the window's L): the
    /// pipelines stay, and the next render binds the layers.
    pub fn set_layers(&mut self, gpu: &Gpu, layers: &[RgbaImage]) -> Result<()> {
        self.textures = layers::upload_layers(gpu, layers)?;
        self.target = None;
        Ok(())
    }

    /// The modules' texts it traces in place of the built-in ones (the last [`Tracer::set_texts`]
    /// took), if any.
    pub fn texts(&self) -> Option<&[String]> {
        self.watched.as_deref()
    }

    /// Replaces the modules' texts (one per module, in order), as `--watch` reads them: checked
    /// with naga first, so that a mistake leaves the tracer, its pipelines and its last image
    /// as they were, and is told in one line with its module and line.
    pub fn set_texts(&mut self, texts: Vec<String>, options: &RenderOptions) -> Result<()> {
        if texts.len() != self.modules.len() {
            return Err(Error::runtime("set_texts needs one text per module"));
        }
        let old = self.watched.replace(texts);
        if let Err(e) = self
            .source(
                generated::stack_size(self.features, &self.scene, options.max_depth),
                options.method,
            )
            .check_one_line()
        {
            self.watched = old;
            return Err(e);
        }
        self.shaders.clear();
        self.pipelines.clear();
        self.generation += 1;
        Ok(())
    }

    /// The scene uniform's bytes as the GPU holds them: what the last render traced with.
    pub fn uniform_bytes(&self, gpu: &Gpu) -> Result<Vec<u8>> {
        let size = self.uniform.size();
        let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("uniform readback"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("uniform readback"),
        });
        encoder.copy_buffer_to_buffer(&self.uniform, 0, &readback, 0, size);
        gpu.queue.submit([encoder.finish()]);
        gpu.read_buffer(&readback, <[u8]>::to_vec)
    }

    /// The stage's modules, in order.
    pub fn modules(&self) -> &'static [Module] {
        self.modules
    }

    /// Whether a render starts with the pink clear. The lecture clears so that a pixel the shader
    /// never wrote shows; the shipped `main.wgsl` stores every pixel of the image (its
    /// invocations past the edge trace but store nothing, the others always store), so with it
    /// the clear would only be overwritten, and on lavapipe it is a measurable share of a simple
    /// stage's render (docs/speed.md, rule 12). Any other `main` (an edited one under `--watch`, a
    /// benchmark's or a test's variant) gets the clear, and pink shows what it leaves out.
    pub fn clears_to_pink(&self) -> bool {
        let shipped_main = self.modules.iter().position(|m| *m == shader::MAIN).is_some_and(|i| {
            self.watched
                .as_ref()
                .is_none_or(|texts| texts[i] == shader::MAIN.source)
        });
        self.tuning.always_clear || !shipped_main
    }

    /// Records the pink clear (where [`Tracer::clears_to_pink`]) and the ray-tracing dispatch into
    /// `encoder`.
    pub fn encode(&mut self, gpu: &Gpu, encoder: &mut wgpu::CommandEncoder, options: &RenderOptions) -> Result<()> {
        self.encode_rows(gpu, encoder, options, 0..options.height)
    }

    /// Records the dispatch that traces image rows `rows` (and the rest of their last tile of
    /// rows, [`Tuning::tile`]), after the pink clear if they start at row 0 and the render
    /// clears ([`Tracer::clears_to_pink`]) or leaves rows to later bands, so that a long render can go
    /// band by band. The uniform is written for these rows: submit each band
    /// before encoding the next.
    pub fn encode_rows(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        options: &RenderOptions,
        rows: std::ops::Range<u32>,
    ) -> Result<()> {
        pipelines::check_rows(self.tuning.rows_per_invocation)?;
        self.ensure_target(gpu, options.width, options.height)?;
        gpu.queue.write_buffer(
            &self.uniform,
            0,
            bytemuck::bytes_of(&uniform(&self.scene_for(options.method), options, rows.start)),
        );
        let [wx, wy] = self.tuning.tile();
        // A handle (wgpu pipelines are reference-counted), so that `self` is free again.
        let pipeline = self.pipeline(gpu, options, rows.start)?.clone();
        let target = self.target.as_ref().expect("ensure_target made it");
        // A band that stops short of the bottom leaves rows to later bands, which show pink
        // meanwhile, whatever the shader.
        if rows.start == 0 && (self.clears_to_pink() || rows.end < options.height) {
            encode_pink_clear(encoder, &target.view);
        }
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("ray trace"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &target.bind_group, &[]);
        // Round up to whole workgroups; the shader stores none of the pixels past the edge.
        let height = rows.end.min(target.height).saturating_sub(rows.start);
        pass.dispatch_workgroups(target.width.div_ceil(wx), height.div_ceil(wy), 1);
        Ok(())
    }

    /// Traces image rows `rows` only ([`Tracer::encode_rows`]) and waits for the device.
    pub fn dispatch_rows(&mut self, gpu: &Gpu, options: &RenderOptions, rows: std::ops::Range<u32>) -> Result<()> {
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("render rows"),
        });
        self.encode_rows(gpu, &mut encoder, options, rows)?;
        gpu.queue.submit([encoder.finish()]);
        gpu.wait()?;
        gpu.check()
    }

    /// Traces the image and waits for the device: the render time, without the readback.
    pub fn dispatch(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<()> {
        self.dispatch_rows(gpu, options, 0..options.height)
    }

    /// Copies the last render's image back to the CPU.
    pub fn read_back(&self, gpu: &Gpu) -> Result<RgbaImage> {
        let target = self
            .target
            .as_ref()
            .ok_or_else(|| Error::runtime("nothing has been rendered yet"))?;
        gpu.copy_out(&target.texture, &target.readback)
    }

    /// What the tracer's modules bring: a stack (and so a depth), textures.
    pub fn features(&self) -> Features {
        self.features
    }

    /// The ray counts of the last render that counted rays ([`Tracer::count_rays`]; a render
    /// with it off leaves the counts as they were).
    pub fn read_rays(&self, gpu: &Gpu) -> Result<RayStats> {
        let counts = self.read_ray_counts(gpu)?;
        Ok(RayStats {
            total: counts.iter().map(|&c| u64::from(c)).sum(),
            max: counts.iter().copied().max().unwrap_or(0),
            pixels: counts.len() as u64,
        })
    }

    /// Rays of the ray tree traced for each pixel of the last render that counted rays, row by row.
    pub fn read_ray_counts(&self, gpu: &Gpu) -> Result<Vec<u32>> {
        let target = self
            .target
            .as_ref()
            .ok_or_else(|| Error::runtime("nothing has been rendered yet"))?;
        let raw = gpu.copy_out(&target.counts, &target.counts_readback)?.into_raw();
        Ok(bytemuck::pod_collect_to_vec(&raw))
    }

    /// Renders one image and reads it back.
    pub fn render(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<Rendered> {
        self.dispatch(gpu, options)?;
        self.read_render(gpu)
    }

    /// Reads back the image, and the ray counts where they were counted, of a render already
    /// dispatched (whole, or band by band).
    pub fn read_render(&self, gpu: &Gpu) -> Result<Rendered> {
        let rays = if self.count_rays {
            self.read_rays(gpu)?
        } else {
            RayStats::default()
        };
        Ok(Rendered {
            image: self.read_back(gpu)?,
            rays,
        })
    }
}
