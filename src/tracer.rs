//! The compute ray tracer: the stage's whole shader (the constants Rust owns, then its modules),
//! the pipelines it is specialised into and their cache, the image it traces into, and the
//! dispatch. [`Tracer::render`] is the one call that the window, the headless run, the tests and
//! the benchmarks all make; the readback itself is the device's ([`Gpu::copy_out`]).

use std::collections::HashMap;

use image::RgbaImage;
use wgpu::util::DeviceExt;

use crate::error::{Error, Result};
use crate::gpu::{self, Gpu};
use crate::scene::{Frame, Scene, SceneUniform};
use crate::settings::{Method, RenderOptions, SEED, sample_grid};
use crate::shader::{self, Composed, Knobs, Module};

/// The lecture's clear colour, so that a pixel the shader never wrote shows.
pub const PINK: [u8; 4] = [250, 128, 255, 255];

/// The storage texture's format.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Where the tracer's shader finds each resource: `@binding(N)` in `main.wgsl`, `scene.wgsl`
/// and `texture.wgsl` (a test checks the WGSL against these).
pub mod binding {
    /// The storage texture the image is traced into.
    pub const OUTPUT: u32 = 0;
    /// The scene uniform.
    pub const SCENE: u32 = 1;
    /// The texture layers.
    pub const TEXTURES: u32 = 2;
    /// Their sampler.
    pub const SAMPLER: u32 = 3;
    /// Rays traced per pixel.
    pub const RAY_COUNTS: u32 = 4;
}

/// How the GPU runs a render, apart from what is rendered ([`RenderOptions`]): the benchmarks
/// change these, nothing else does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GpuKnobs {
    /// Invocations per workgroup, x by y: 64 x 4 unless a benchmark says otherwise.
    pub workgroup: [u32; 2],
    /// Record the rays traced per pixel (`COUNT_RAYS`); the speed benchmarks turn it off.
    pub count_rays: bool,
    /// Pixels each invocation traces, one under the other (`ROWS_PER_INVOCATION`): 1 to
    /// [`MAX_ROWS_PER_INVOCATION`], 4 unless a benchmark says otherwise; 1 is the lecture's one
    /// invocation per pixel.
    pub rows_per_invocation: u32,
    /// Clear to pink before every render, even where the shader is known to store every pixel
    /// ([`Tracer::clears`]): for the tests that look for pink, and for benchmarks that time a
    /// changed `main.wgsl`, which always clears, against the shipped one.
    pub always_clear: bool,
    /// Make even the framework's own shader with wgpu's loop counters, as an edited text gets
    /// ([`Composed::loops_end`]): for benchmarks that time modules of their own against the
    /// program's, and tests. Set it before the first render, for the shader is made once.
    pub loop_counters: bool,
}

/// The most pixels one invocation of `main.wgsl` traces.
pub const MAX_ROWS_PER_INVOCATION: u32 = 4;

impl GpuKnobs {
    /// The pixels one workgroup covers, x by y: its invocations, and their rows.
    pub fn tile(&self) -> [u32; 2] {
        let [x, y] = self.workgroup;
        [x, y * self.rows_per_invocation]
    }
}

impl Default for GpuKnobs {
    fn default() -> Self {
        GpuKnobs {
            // Rows of 64: measured best or within a few per cent of the best shape of at most
            // 256 invocations on lavapipe, for every stage (cargo bench --bench breakdown,
            // docs/speed.md); 256 is also what WebGPU allows everywhere.
            workgroup: [64, 4],
            count_rays: true,
            // Four pixels share an invocation's fixed cost, which pays on stages 2-6 and is level
            // or a little slower on 7-10 (docs/speed.md, rule 8). More would add little and
            // lengthen the driver's compile, which grows with the code written out.
            rows_per_invocation: 4,
            always_clear: false,
            loop_counters: false,
        }
    }
}

/// How many rays of the ray tree were traced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayStats {
    pub total: u64,
    /// The most in one pixel.
    pub max: u32,
    pub pixels: u64,
}

impl RayStats {
    pub fn mean(&self) -> f64 {
        self.total as f64 / self.pixels.max(1) as f64
    }
}

impl std::fmt::Display for RayStats {
    /// "1.00 rays per pixel (max 1)".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:.2} rays per pixel (max {})", self.mean(), self.max)
    }
}

/// A finished render.
#[derive(Clone, Debug)]
pub struct Rendered {
    pub image: RgbaImage,
    pub rays: RayStats,
}

/// The texture the shader draws into, and what reads it back; remade when the size changes.
struct Target {
    width: u32,
    height: u32,
    view: wgpu::TextureView,
    texture: wgpu::Texture,
    readback: wgpu::Buffer,
    /// Rays traced per pixel (r32uint), and its readback.
    counts: wgpu::Texture,
    counts_readback: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct PipelineKey {
    stack_size: u32,
    workgroup: [u32; 2],
    rows_per_invocation: u32,
    method: Method,
    count_rays: bool,
    sample_grid: u32,
    /// Bands of rows past the first (`BANDED`).
    banded: bool,
}

impl PipelineKey {
    fn new(knobs: Knobs, scene: &Scene, gpu_knobs: GpuKnobs, options: &RenderOptions, first_row: u32) -> PipelineKey {
        PipelineKey {
            banded: first_row > 0,
            stack_size: stack_size(knobs, scene, options.max_depth),
            workgroup: gpu_knobs.workgroup,
            rows_per_invocation: gpu_knobs.rows_per_invocation,
            method: options.method,
            count_rays: gpu_knobs.count_rays,
            sample_grid: sample_grid(options.samples),
        }
    }

    /// The pipeline-overridable constants of the shader, by name.
    fn constants(&self) -> Vec<(&'static str, f64)> {
        let [x, y] = self.workgroup;
        let mut constants = vec![
            ("WORKGROUP_X", f64::from(x)),
            ("WORKGROUP_Y", f64::from(y)),
            ("ROWS_PER_INVOCATION", f64::from(self.rows_per_invocation)),
            self.method.constant(),
            ("COUNT_RAYS", f64::from(u8::from(self.count_rays))),
            ("SAMPLE_GRID", f64::from(self.sample_grid)),
        ];
        // Only where it is on, so that a shader from before bands (the `ab` bench's older
        // revisions) still takes the constants of an ordinary render.
        if self.banded {
            constants.push(("BANDED", 1.0));
        }
        constants
    }
}

/// The stack entries a render `max_depth` deep needs with `knobs` (1 for stages without a stack).
pub fn stack_size(knobs: Knobs, scene: &Scene, max_depth: u32) -> u32 {
    if knobs.stack { scene.stack_size(max_depth) } else { 1 }
}

/// The pipeline-overridable constants that a whole-image render of `scene` with `options`
/// compiles the stage's shader with (`modules` say which knobs it has).
pub fn pipeline_constants(
    modules: &[Module],
    scene: &Scene,
    gpu_knobs: GpuKnobs,
    options: &RenderOptions,
) -> Vec<(&'static str, f64)> {
    PipelineKey::new(Knobs::of(modules), scene, gpu_knobs, options, 0).constants()
}

/// The scene uniform for a dispatch with `options` whose first row is `first_row`.
pub fn uniform(scene: &Scene, options: &RenderOptions, first_row: u32) -> SceneUniform {
    scene.uniform(Frame {
        first_row,
        ..Frame::new(options.max_depth, options.threshold, SEED)
    })
}

pub struct Tracer {
    modules: &'static [Module],
    scene: Scene,
    knobs: Knobs,
    /// How the GPU runs each render; the benchmarks set it.
    pub gpu_knobs: GpuKnobs,
    bind_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    shaders: HashMap<u32, wgpu::ShaderModule>,
    pipelines: HashMap<PipelineKey, wgpu::ComputePipeline>,
    uniform: wgpu::Buffer,
    textures: wgpu::TextureView,
    sampler: wgpu::Sampler,
    target: Option<Target>,
    /// The modules' texts as `--watch` last read them, in the modules' order; None for the
    /// texts built into the binary.
    texts: Option<Vec<String>>,
    /// Counts the shader's changes (its texts or the scene's objects), so that a pipeline
    /// compiled from an older shader is not adopted.
    generation: u64,
}

/// The whole shader for `modules` tracing `scene`: the prelude of the constants that Rust owns
/// (the framework's, the scene's objects, and the stack sized for `stack_size` waiting rays, at
/// least 1 since WGSL has no empty arrays), then the modules.
pub fn shader_source(modules: &[Module], scene: &Scene, stack_size: u32) -> Composed {
    shader::compose(&prelude(scene, stack_size), modules)
}

/// What [`shader_source`] puts before the modules.
fn prelude(scene: &Scene, stack_size: u32) -> String {
    format!(
        "{}{}// The ray stack's size, from the scene and the depth (framework/tracer.rs).\nconst STACK_SIZE: u32 = {}u;\n",
        crate::scene::wgsl_constants(),
        scene.wgsl_objects(),
        stack_size.max(1)
    )
}

impl Tracer {
    /// A tracer for one stage's shader and scene; `layers` are the scene's texture images.
    pub fn new(gpu: &Gpu, modules: &'static [Module], scene: Scene, layers: &[RgbaImage]) -> Result<Tracer> {
        scene.check().map_err(Error::runtime)?;
        let device = &gpu.device;
        let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty,
            count: None,
        };
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("tracer"),
            entries: &[
                entry(
                    binding::OUTPUT,
                    wgpu::BindingType::StorageTexture {
                        access: wgpu::StorageTextureAccess::WriteOnly,
                        format: FORMAT,
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                ),
                entry(
                    binding::SCENE,
                    wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                ),
                entry(
                    binding::TEXTURES,
                    wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2Array,
                        multisampled: false,
                    },
                ),
                entry(
                    binding::SAMPLER,
                    wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                ),
                entry(
                    binding::RAY_COUNTS,
                    wgpu::BindingType::StorageTexture {
                        access: wgpu::StorageTextureAccess::WriteOnly,
                        format: wgpu::TextureFormat::R32Uint,
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                ),
            ],
        });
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
        let textures = upload_layers(gpu, layers)?;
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
            knobs: Knobs::of(modules),
            gpu_knobs: GpuKnobs::default(),
            bind_layout,
            pipeline_layout,
            shaders: HashMap::new(),
            pipelines: HashMap::new(),
            uniform,
            textures,
            sampler,
            target: None,
            texts: None,
            generation: 0,
        })
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Replaces the scene. A moved camera or light are uniform values; a scene whose prelude
    /// differs (other objects or materials) is another shader, compiled at the next render.
    pub fn set_scene(&mut self, scene: Scene) -> Result<()> {
        scene.check().map_err(Error::runtime)?;
        if self.scene.wgsl_objects() != scene.wgsl_objects() {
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

    /// The stack entries a render with `options` needs (1 for stages without a stack).
    pub fn stack_size(&self, options: &RenderOptions) -> u32 {
        stack_size(self.knobs, &self.scene, options.max_depth)
    }

    /// Checks a size against the device's limits before anything is allocated.
    pub fn check_size(gpu: &Gpu, width: u32, height: u32) -> Result<()> {
        let limits = gpu.device.limits();
        let max = limits.max_texture_dimension_2d;
        if width == 0 || height == 0 {
            return Err(Error::usage(format!(
                "the image size {width}x{height} is empty; give a width and height of at least 1"
            )));
        }
        if width > max || height > max {
            return Err(Error::usage(format!(
                "the image size {width}x{height} is above this adapter's largest texture side, {max}; use --width and --height up to {max}"
            )));
        }
        let bytes = u64::from(gpu::padded_row(width)) * u64::from(height);
        if bytes > limits.max_buffer_size {
            return Err(Error::usage(format!(
                "the image size {width}x{height} needs a {} MiB readback buffer, above this device's limit of {} MiB; use a smaller size",
                bytes >> 20,
                limits.max_buffer_size >> 20
            )));
        }
        Ok(())
    }

    fn key(&self, options: &RenderOptions) -> PipelineKey {
        self.key_for_rows(options, 0)
    }

    fn key_for_rows(&self, options: &RenderOptions, first_row: u32) -> PipelineKey {
        PipelineKey::new(self.knobs, &self.scene, self.gpu_knobs, options, first_row)
    }

    /// Makes the pipeline a render with `options` needs and has the driver compile it, with a
    /// dispatch of [`warm_up_size`], so that the render itself is not the first dispatch.
    pub fn compile(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<()> {
        if let Some(job) = self.compile_job(options) {
            self.adopt(job.run(gpu)?);
        }
        Ok(())
    }

    /// Whether the pipeline a render with `options` needs is made already (the first dispatch
    /// with a new one compiles it, which can take a while).
    pub fn is_compiled(&self, options: &RenderOptions) -> bool {
        self.pipelines.contains_key(&self.key(options))
    }

    fn pipeline(&mut self, gpu: &Gpu, options: &RenderOptions, first_row: u32) -> Result<&wgpu::ComputePipeline> {
        let key = self.key_for_rows(options, first_row);
        if !self.pipelines.contains_key(&key) {
            if !self.shaders.contains_key(&key.stack_size) {
                let module = gpu.shader("tracer", &self.source(key.stack_size))?;
                self.shaders.insert(key.stack_size, module);
            }
            let module = &self.shaders[&key.stack_size];
            let pipeline = make_pipeline(gpu, module, &self.pipeline_layout, &key)?;
            self.pipelines.insert(key, pipeline);
        }
        Ok(&self.pipelines[&key])
    }

    /// The work of compiling the pipeline that a render with `options` needs, to be run away
    /// from the render loop (the window runs it on another thread, and keeps showing the last
    /// image meanwhile); None if it is compiled already. Hand the result to [`Tracer::adopt`].
    pub fn compile_job(&self, options: &RenderOptions) -> Option<CompileJob> {
        let key = self.key(options);
        (!self.pipelines.contains_key(&key)).then(|| CompileJob {
            key,
            generation: self.generation,
            size: warm_up_size(options.width, options.height),
            // The stack size's module, if a pipeline made it already (the M key changes only
            // the method, a pipeline constant).
            shader: match self.shaders.get(&key.stack_size) {
                Some(module) => Shader::Made(module.clone()),
                None => Shader::Composed(self.source(key.stack_size)),
            },
            layout: self.pipeline_layout.clone(),
            bind_layout: self.bind_layout.clone(),
            uniform: self.uniform.clone(),
            textures: self.textures.clone(),
            sampler: self.sampler.clone(),
        })
    }

    /// The whole shader for `stack_size` waiting rays, from the modules' current texts.
    fn source(&self, stack_size: u32) -> Composed {
        let composed = match &self.texts {
            // Texts that are the modules' own, as `--watch` reads them before any edit, make the
            // program's own shader, without the loop counters an edited one gets.
            Some(texts) if !self.modules.iter().zip(texts).all(|(m, t)| m.source == t) => shader::compose_texts(
                &prelude(&self.scene, stack_size),
                self.modules.iter().zip(texts).map(|(m, t)| (m.name, t.as_str())),
            ),
            _ => shader_source(self.modules, &self.scene, stack_size),
        };
        if self.gpu_knobs.loop_counters {
            composed.with_loop_counters()
        } else {
            composed
        }
    }

    /// Whether the tracer's shader gets wgpu's loop counters: when a text differs from its
    /// module's (`--watch` after an edit), or with [`GpuKnobs::loop_counters`].
    pub fn loop_counters(&self) -> bool {
        !self.source(1).loops_end()
    }

    /// Replaces the modules' texts (one per module, in order), as `--watch` reads them: checked
    /// with naga first, so that a mistake leaves the tracer, its pipelines and its last image
    /// as they were, and is told in one line with its module and line.
    pub fn set_texts(&mut self, texts: Vec<String>, options: &RenderOptions) -> Result<()> {
        if texts.len() != self.modules.len() {
            return Err(Error::runtime("set_texts needs one text per module"));
        }
        let old = self.texts.replace(texts);
        if let Err(e) = self.source(self.stack_size(options)).check_one_line() {
            self.texts = old;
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

    /// Takes a pipeline that a [`CompileJob`] made into the cache.
    pub fn adopt(&mut self, compiled: Compiled) {
        if compiled.generation != self.generation {
            return;
        }
        self.shaders.entry(compiled.key.stack_size).or_insert(compiled.module);
        self.pipelines.insert(compiled.key, compiled.pipeline);
    }

    fn ensure_target(&mut self, gpu: &Gpu, width: u32, height: u32) -> Result<()> {
        if self
            .target
            .as_ref()
            .is_some_and(|t| (t.width, t.height) == (width, height))
        {
            return Ok(());
        }
        Self::check_size(gpu, width, height)?;
        let device = &gpu.device;
        let texture_descriptor = wgpu::TextureDescriptor {
            label: Some("ray traced image"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            // Storage for the shader, render attachment for the pink clear, binding for the
            // window's quad, copy source for the readback.
            usage: wgpu::TextureUsages::STORAGE_BINDING
                | wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        };
        let texture = device.create_texture(&texture_descriptor);
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("image readback"),
            size: u64::from(gpu::padded_row(width)) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let counts = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("rays per pixel"),
            format: wgpu::TextureFormat::R32Uint,
            usage: wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::COPY_SRC,
            ..texture_descriptor
        });
        let counts_view = counts.create_view(&wgpu::TextureViewDescriptor::default());
        let counts_readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("rays per pixel readback"),
            size: u64::from(gpu::padded_row(width)) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let resources = Resources {
            layout: &self.bind_layout,
            uniform: &self.uniform,
            textures: &self.textures,
            sampler: &self.sampler,
        };
        let bind_group = resources.bind_group(gpu, &view, &counts_view);
        self.target = Some(Target {
            width,
            height,
            view,
            texture,
            readback,
            counts,
            counts_readback,
            bind_group,
        });
        Ok(())
    }

    /// Whether a render starts with the pink clear. The lecture clears so that a pixel the shader
    /// never wrote shows; the shipped `main.wgsl` stores every pixel of the image (its
    /// invocations past the edge trace but store nothing, the others always store), so with it
    /// the clear would only be overwritten, and on lavapipe it is a measurable share of a simple
    /// stage's render (docs/speed.md, rule 12). Any other `main` (an edited one under `--watch`, a
    /// benchmark's or a test's variant) gets the clear, and pink shows what it leaves out.
    pub fn clears(&self) -> bool {
        let shipped_main = self
            .modules
            .iter()
            .position(|m| *m == shader::MAIN)
            .is_some_and(|i| self.texts.as_ref().is_none_or(|texts| texts[i] == shader::MAIN.source));
        self.gpu_knobs.always_clear || !shipped_main
    }

    /// Records the pink clear (where [`Tracer::clears`]) and the ray-tracing dispatch into
    /// `encoder`.
    pub fn encode(&mut self, gpu: &Gpu, encoder: &mut wgpu::CommandEncoder, options: &RenderOptions) -> Result<()> {
        self.encode_rows(gpu, encoder, options, 0..options.height)
    }

    /// Records the dispatch that traces image rows `rows` (and the rest of their last tile of
    /// rows, [`GpuKnobs::tile`]), after the pink clear if they start at row 0 and the render
    /// clears ([`Tracer::clears`]) or leaves rows to later bands, so that a long render can go
    /// band by band. The uniform is written for these rows: submit each band
    /// before encoding the next.
    pub fn encode_rows(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        options: &RenderOptions,
        rows: std::ops::Range<u32>,
    ) -> Result<()> {
        check_rows(self.gpu_knobs.rows_per_invocation)?;
        self.ensure_target(gpu, options.width, options.height)?;
        gpu.queue.write_buffer(
            &self.uniform,
            0,
            bytemuck::bytes_of(&uniform(&self.scene, options, rows.start)),
        );
        let [wx, wy] = self.gpu_knobs.tile();
        // A handle (wgpu pipelines are reference-counted), so that `self` is free again.
        let pipeline = self.pipeline(gpu, options, rows.start)?.clone();
        let target = self.target.as_ref().expect("ensure_target made it");
        // A band that stops short of the bottom leaves rows to later bands, which show pink
        // meanwhile, whatever the shader.
        if rows.start == 0 && (self.clears() || rows.end < options.height) {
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

    /// Bytes of memory a render of `width` x `height` takes, GPU and CPU together: the image
    /// and the ray counts, each on the device, in its readback buffer and on the CPU.
    pub fn memory_needed(width: u32, height: u32) -> u64 {
        let texels = u64::from(width) * u64::from(height) * 4;
        let readback = u64::from(gpu::padded_row(width)) * u64::from(height);
        2 * (texels + readback + texels)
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

    /// Whether the shader walks a ray tree with a stack (and so has a depth).
    pub fn uses_stack(&self) -> bool {
        self.knobs.stack
    }

    /// The ray counts of the last render that counted rays (`GpuKnobs::count_rays`; a render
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
        self.finish(gpu)
    }

    /// Reads back the image, and the ray counts where they were counted, of a render already
    /// dispatched (whole, or band by band).
    pub fn finish(&self, gpu: &Gpu) -> Result<Rendered> {
        let rays = if self.gpu_knobs.count_rays {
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

/// Records the lecture's pink clear of `view` into `encoder`: a render pass that only clears.
pub fn encode_pink_clear(encoder: &mut wgpu::CommandEncoder, view: &wgpu::TextureView) {
    let [r, g, b, a] = PINK.map(|c| f64::from(c) / 255.0);
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("pink clear"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}

/// Refuses more pixels per invocation than `main.wgsl` writes out, which would leave rows pink.
fn check_rows(rows_per_invocation: u32) -> Result<()> {
    if (1..=MAX_ROWS_PER_INVOCATION).contains(&rows_per_invocation) {
        return Ok(());
    }
    Err(Error::runtime(format!(
        "GpuKnobs::rows_per_invocation is {rows_per_invocation}; main.wgsl traces 1 to {MAX_ROWS_PER_INVOCATION} rows per invocation"
    )))
}

/// The compute pipeline for `key`, from the stage's shader `module`.
fn make_pipeline(
    gpu: &Gpu,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: &PipelineKey,
) -> Result<wgpu::ComputePipeline> {
    check_rows(key.rows_per_invocation)?;
    let constants = key.constants();
    gpu.compute_pipeline("tracer", module, Some(layout), "main", &constants)
}

/// What the tracer's bind group holds besides the two images it writes.
struct Resources<'a> {
    layout: &'a wgpu::BindGroupLayout,
    uniform: &'a wgpu::Buffer,
    textures: &'a wgpu::TextureView,
    sampler: &'a wgpu::Sampler,
}

impl Resources<'_> {
    /// The bind group for tracing into `output`, counting rays into `counts`.
    fn bind_group(&self, gpu: &Gpu, output: &wgpu::TextureView, counts: &wgpu::TextureView) -> wgpu::BindGroup {
        gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tracer"),
            layout: self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: binding::OUTPUT,
                    resource: wgpu::BindingResource::TextureView(output),
                },
                wgpu::BindGroupEntry {
                    binding: binding::SCENE,
                    resource: self.uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: binding::TEXTURES,
                    resource: wgpu::BindingResource::TextureView(self.textures),
                },
                wgpu::BindGroupEntry {
                    binding: binding::SAMPLER,
                    resource: wgpu::BindingResource::Sampler(self.sampler),
                },
                wgpu::BindGroupEntry {
                    binding: binding::RAY_COUNTS,
                    resource: wgpu::BindingResource::TextureView(counts),
                },
            ],
        })
    }
}

/// The size of a dispatch that compiles a pipeline for renders of `width` x `height`: as small
/// as can be, but a power of two on the same sides as the render. llvmpipe compiles a shader's
/// image code apart for power-of-two and other sizes, so a 1 x 1 warm-up leaves a 320 x 240
/// render to compile again at its first dispatch.
pub fn warm_up_size(width: u32, height: u32) -> (u32, u32) {
    let side = |n: u32| if n.is_power_of_two() { 1 } else { 3 };
    (side(width), side(height))
}

/// A pipeline to compile away from the render loop ([`Tracer::compile_job`]).
pub struct CompileJob {
    key: PipelineKey,
    /// The tracer's texts' generation it was made from.
    generation: u64,
    /// The warm-up dispatch's size ([`warm_up_size`]).
    size: (u32, u32),
    shader: Shader,
    layout: wgpu::PipelineLayout,
    bind_layout: wgpu::BindGroupLayout,
    uniform: wgpu::Buffer,
    textures: wgpu::TextureView,
    sampler: wgpu::Sampler,
}

/// A [`CompileJob`]'s shader: a module made already, or the source to make one from.
enum Shader {
    Made(wgpu::ShaderModule),
    Composed(Composed),
}

/// A pipeline compiled by a [`CompileJob`], and its module, for [`Tracer::adopt`].
pub struct Compiled {
    key: PipelineKey,
    generation: u64,
    pipeline: wgpu::ComputePipeline,
    module: wgpu::ShaderModule,
}

impl CompileJob {
    /// Makes the pipeline and dispatches it once over a tiny image of its own: a driver such as
    /// lavapipe compiles the shader at its first dispatch, and keeps the result with the
    /// pipeline.
    pub fn run(self, gpu: &Gpu) -> Result<Compiled> {
        let module = match self.shader {
            Shader::Made(module) => module,
            Shader::Composed(source) => gpu.shader("tracer", &source)?,
        };
        let pipeline = make_pipeline(gpu, &module, &self.layout, &self.key)?;
        let texture = |format| {
            gpu.device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("compile-only target"),
                    size: wgpu::Extent3d {
                        width: self.size.0,
                        height: self.size.1,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::STORAGE_BINDING,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let (output, counts) = (texture(FORMAT), texture(wgpu::TextureFormat::R32Uint));
        let resources = Resources {
            layout: &self.bind_layout,
            uniform: &self.uniform,
            textures: &self.textures,
            sampler: &self.sampler,
        };
        let bind_group = resources.bind_group(gpu, &output, &counts);
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("compile only"),
        });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("compile only"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            pass.dispatch_workgroups(1, 1, 1);
        }
        gpu.queue.submit([encoder.finish()]);
        // No `gpu.check()` here: the uncaptured errors are the render loop's to report, and the
        // pipeline's own were caught by its error scope.
        gpu.wait()?;
        Ok(Compiled {
            key: self.key,
            generation: self.generation,
            pipeline,
            module,
        })
    }
}

/// How many layers the texture array holds for `images` of them: at least two, and never a
/// multiple of 6. wgpu's OpenGL backend cannot be told a texture's view type and guesses it
/// from the layer count: one layer becomes a plain 2D texture and a multiple of 6 (of square
/// layers) a cube map, which then sample black through the shader's `texture_2d_array`. The
/// layers past the images are white and never read.
pub fn texture_layers(images: usize) -> usize {
    match images {
        0 | 1 => 2,
        n if n % 6 == 0 => n + 1,
        n => n,
    }
}

/// The texture layers as the tracer uploads them: the scene's, then white ones up to
/// [`texture_layers`], all of the first one's size (1 x 1 without any).
pub fn padded_layers(layers: &[RgbaImage]) -> Vec<RgbaImage> {
    let (width, height) = layers.first().map_or((1, 1), RgbaImage::dimensions);
    let white = RgbaImage::from_pixel(width, height, image::Rgba([255; 4]));
    let mut padded = layers.to_vec();
    padded.resize(texture_layers(layers.len()), white);
    padded
}

/// The scene's images as one texture array, padded with white layers ([`texture_layers`]; 1 x 1
/// when the scene has no images).
fn upload_layers(gpu: &Gpu, layers: &[RgbaImage]) -> Result<wgpu::TextureView> {
    let (width, height) = layers.first().map_or((1, 1), RgbaImage::dimensions);
    if layers.iter().any(|l| l.dimensions() != (width, height)) {
        return Err(Error::runtime("texture layers differ in size"));
    }
    let layers = padded_layers(layers);
    let data: Vec<u8> = layers.iter().flat_map(|l| l.as_raw().iter().copied()).collect();
    let texture = gpu.device.create_texture_with_data(
        &gpu.queue,
        &wgpu::TextureDescriptor {
            label: Some("textures"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: layers.len() as u32,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            // The lecture samples its images as they are: no sRGB decoding.
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &data,
    );
    Ok(texture.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(wgpu::TextureViewDimension::D2Array),
        ..Default::default()
    }))
}
