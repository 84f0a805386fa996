//! The compute pipelines a tracer's shader is specialised into: their key (what a pipeline
//! constant or the shader's text depends on), their cache, and the jobs that compile them away
//! from the render loop.

use std::borrow::Cow;

use super::Tracer;
use super::Tuning;
use crate::error::{Error, Result};
use crate::generated::{MAX_ROWS_PER_INVOCATION, stack_size};
use crate::gpu::Gpu;
use crate::scene::Scene;
use crate::settings::{Method, RenderOptions, sample_grid};
use crate::shader::{Composed, Features};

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

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct PipelineKey {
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
    pub(super) fn new(
        features: Features,
        scene: &Scene,
        tuning: Tuning,
        count_rays: bool,
        options: &RenderOptions,
        first_row: u32,
    ) -> PipelineKey {
        PipelineKey {
            banded: first_row > 0,
            stack_size: stack_size(features, scene, options.max_depth),
            workgroup: tuning.workgroup,
            rows_per_invocation: tuning.rows_per_invocation,
            method: options.method,
            count_rays,
            sample_grid: sample_grid(options.samples),
        }
    }

    /// What the shader's text depends on: the stack's size, and the method, whose scene is the
    /// robust one's about its centre ([`Scene::about_centre`]).
    pub(super) fn shader(&self) -> (u32, Method) {
        (self.stack_size, self.method)
    }

    /// The pipeline-overridable constants of the shader, by name.
    pub(super) fn constants(&self) -> Vec<(&'static str, f64)> {
        let [x, y] = self.workgroup;
        let constants = vec![
            ("WORKGROUP_X", f64::from(x)),
            ("WORKGROUP_Y", f64::from(y)),
            self.method.constant(),
            ("COUNT_RAYS", f64::from(u8::from(self.count_rays))),
            ("SAMPLE_GRID", f64::from(self.sample_grid)),
            ("BANDED", f64::from(u8::from(self.banded))),
        ];
        constants
    }
}

impl Tracer {
    /// The scene as `method` traces it ([`Tuning::scene_for`]).
    pub(super) fn scene_for(&self, method: Method) -> Cow<'_, Scene> {
        self.tuning.scene_for(&self.scene, method)
    }

    fn key(&self, options: &RenderOptions) -> PipelineKey {
        self.key_for_rows(options, 0)
    }

    fn key_for_rows(&self, options: &RenderOptions, first_row: u32) -> PipelineKey {
        PipelineKey::new(
            self.features,
            &self.scene,
            self.tuning,
            self.count_rays,
            options,
            first_row,
        )
    }

    /// Makes the pipeline a render with `options` needs and has the driver compile it, with a
    /// dispatch of [`warm_up_size`], so that the render itself is not the first dispatch.
    pub fn compile(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<()> {
        if let Some(job) = self.compile_job(options) {
            self.add_compiled(job.run(gpu)?);
        }
        Ok(())
    }

    /// Whether the pipeline a render with `options` needs is made already (the first dispatch
    /// with a new one compiles it, which can take a while).
    pub fn is_compiled(&self, options: &RenderOptions) -> bool {
        self.pipelines.contains_key(&self.key(options))
    }

    pub(super) fn pipeline(
        &mut self,
        gpu: &Gpu,
        options: &RenderOptions,
        first_row: u32,
    ) -> Result<&wgpu::ComputePipeline> {
        let key = self.key_for_rows(options, first_row);
        if !self.pipelines.contains_key(&key) {
            if !self.shaders.contains_key(&key.shader()) {
                let module = gpu.shader("tracer", &self.source(key.stack_size, key.method))?;
                self.shaders.insert(key.shader(), module);
            }
            let module = &self.shaders[&key.shader()];
            let pipeline = make_pipeline(gpu, module, &self.pipeline_layout, &key)?;
            self.pipelines.insert(key, pipeline);
        }
        Ok(&self.pipelines[&key])
    }

    /// The work of compiling the pipeline that a render with `options` needs, to be run away
    /// from the render loop (the window runs it on another thread, and keeps showing the last
    /// image meanwhile); None if it is compiled already. Hand the result to [`Tracer::add_compiled`].
    pub fn compile_job(&self, options: &RenderOptions) -> Option<CompileJob> {
        let key = self.key(options);
        (!self.pipelines.contains_key(&key)).then(|| CompileJob {
            key,
            generation: self.generation,
            size: warm_up_size(options.width, options.height),
            // The module, if a pipeline made it already (more samples change only a constant).
            shader: match self.shaders.get(&key.shader()) {
                Some(module) => JobShader::Module(module.clone()),
                None => JobShader::Source(self.source(key.stack_size, key.method)),
            },
            layout: self.pipeline_layout.clone(),
            bind_layout: self.bind_layout.clone(),
            uniform: self.uniform.clone(),
            textures: self.textures.clone(),
            sampler: self.sampler.clone(),
        })
    }

    /// Takes a pipeline that a [`CompileJob`] made into the cache.
    pub fn add_compiled(&mut self, compiled: Compiled) {
        if compiled.generation != self.generation {
            return;
        }
        self.shaders.entry(compiled.key.shader()).or_insert(compiled.module);
        self.pipelines.insert(compiled.key, compiled.pipeline);
    }
}

/// Refuses more pixels per invocation than [`MAX_ROWS_PER_INVOCATION`].
pub(super) fn check_rows(rows_per_invocation: u32) -> Result<()> {
    if (1..=MAX_ROWS_PER_INVOCATION).contains(&rows_per_invocation) {
        return Ok(());
    }
    Err(Error::runtime(format!(
        "Tuning::rows_per_invocation is {rows_per_invocation}; an invocation traces 1 to {MAX_ROWS_PER_INVOCATION} rows"
    )))
}

/// The layout of the tracer's bind group: the resources at [`binding`].
pub(super) fn bind_group_layout(gpu: &Gpu) -> wgpu::BindGroupLayout {
    let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty,
        count: None,
    };
    gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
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
    })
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
pub(super) struct Resources<'a> {
    pub(super) layout: &'a wgpu::BindGroupLayout,
    pub(super) uniform: &'a wgpu::Buffer,
    pub(super) textures: &'a wgpu::TextureView,
    pub(super) sampler: &'a wgpu::Sampler,
}

impl Resources<'_> {
    /// The bind group for tracing into `output`, counting rays into `counts`.
    pub(super) fn bind_group(
        &self,
        gpu: &Gpu,
        output: &wgpu::TextureView,
        counts: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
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
    shader: JobShader,
    layout: wgpu::PipelineLayout,
    bind_layout: wgpu::BindGroupLayout,
    uniform: wgpu::Buffer,
    textures: wgpu::TextureView,
    sampler: wgpu::Sampler,
}

/// A [`CompileJob`]'s shader: a module made already, or the source to make one from.
enum JobShader {
    Module(wgpu::ShaderModule),
    Source(Composed),
}

/// A pipeline compiled by a [`CompileJob`], and its module, for [`Tracer::add_compiled`].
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
            JobShader::Module(module) => module,
            JobShader::Source(source) => gpu.shader("tracer", &source)?,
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
