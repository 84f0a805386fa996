//! The compute ray tracer: the storage texture, the scene uniform, the pipelines and the
//! dispatch, and the readback. [`Tracer::render`] is the one call that the window, the headless
//! run, the tests and the benchmarks all make.

use std::collections::HashMap;

use image::RgbaImage;
use wgpu::util::DeviceExt;

use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::scene::{Frame, Scene, SceneUniform};
use crate::shader::{self, Composed, Module};

/// The lecture's clear colour, so that a pixel the shader never wrote shows.
pub const PINK: [u8; 4] = [250, 128, 255, 255];

/// The storage texture's format.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The numerical methods a render uses: the lecture's, or the robust ones beside them
/// (`ROBUST` in the shaders).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Method {
    /// The lecture's formulas and fixed ray offsets: the course's images.
    #[default]
    Lecture,
    /// The stable ray/sphere roots, the slab test without inf or NaN, and ray offsets scaled to
    /// the hit point.
    Robust,
}

impl Method {
    /// The shaders' `ROBUST` pipeline constant for this method.
    pub fn constant(self) -> (&'static str, f64) {
        ("ROBUST", f64::from(u8::from(self == Method::Robust)))
    }

    pub fn name(self) -> &'static str {
        match self {
            Method::Lecture => "lecture",
            Method::Robust => "robust",
        }
    }
}

/// What one render is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// The deepest ray of the tree (stage 10; the primary ray is depth 1).
    pub max_depth: u32,
    /// Secondary rays whose weight is at most this are not traced (stage 10).
    pub threshold: f32,
    /// Invocations per workgroup, x by y: 16 x 16 unless a benchmark says otherwise.
    pub workgroup: [u32; 2],
    pub method: Method,
    /// Record the rays traced per pixel (`COUNT_RAYS`); the speed benchmarks turn it off.
    pub count_rays: bool,
    /// Antialiasing samples per pixel: a square, 1 to 64, stratified and seeded.
    pub samples: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 512,
            height: 512,
            max_depth: 4,
            threshold: DEFAULT_THRESHOLD,
            // Measured best or level with 8 x 8 for most stages on lavapipe (benches/stages.rs).
            workgroup: [16, 16],
            method: Method::Lecture,
            count_rays: true,
            samples: 1,
        }
    }
}

/// The antialiasing jitter's seed: fixed, so that every render is the same.
pub const SEED: u32 = 0x5eed_2026;

/// The most antialiasing samples per pixel (an 8 x 8 grid).
pub const MAX_SAMPLES: u32 = 64;

/// Half of one 8-bit step: a ray weighted less cannot move a pixel by a full step unless what it
/// sees is brighter than white.
pub const DEFAULT_THRESHOLD: f32 = 0.5 / 255.0;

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
    method: Method,
    count_rays: bool,
    sample_grid: u32,
    /// The scene's object counts, which the pipeline is specialised for.
    objects: [u32; 4],
}

pub struct Tracer {
    modules: &'static [Module],
    scene: Scene,
    uses_stack: bool,
    bind_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    shaders: HashMap<u32, wgpu::ShaderModule>,
    pipelines: HashMap<PipelineKey, wgpu::ComputePipeline>,
    uniform: wgpu::Buffer,
    textures: wgpu::TextureView,
    sampler: wgpu::Sampler,
    target: Option<Target>,
}

/// The composed shader for `modules`, with the stack sized for `stack_size` waiting rays (at
/// least 1: WGSL has no empty arrays).
pub fn compose(modules: &[Module], stack_size: u32) -> Composed {
    shader::compose(&format!("const STACK_SIZE: u32 = {}u;\n", stack_size.max(1)), modules)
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
                    0,
                    wgpu::BindingType::StorageTexture {
                        access: wgpu::StorageTextureAccess::WriteOnly,
                        format: FORMAT,
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                ),
                entry(
                    1,
                    wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                ),
                entry(
                    2,
                    wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2Array,
                        multisampled: false,
                    },
                ),
                entry(3, wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering)),
                entry(
                    4,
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
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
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
        let uses_stack = shader::uses_stack(modules);
        Ok(Tracer {
            modules,
            scene,
            uses_stack,
            bind_layout,
            pipeline_layout,
            shaders: HashMap::new(),
            pipelines: HashMap::new(),
            uniform,
            textures,
            sampler,
            target: None,
        })
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Replaces the scene (a moved camera or light); the objects' count may not grow past the
    /// uniform's capacity.
    pub fn set_scene(&mut self, scene: Scene) -> Result<()> {
        scene.check().map_err(Error::runtime)?;
        self.scene = scene;
        Ok(())
    }

    /// The rendered texture, for the window to show.
    pub fn output_view(&self) -> Option<&wgpu::TextureView> {
        self.target.as_ref().map(|t| &t.view)
    }

    /// The stack entries a render with `options` needs (1 for stages without a stack).
    pub fn stack_size(&self, options: &RenderOptions) -> u32 {
        if self.uses_stack {
            self.scene.stack_size(options.max_depth)
        } else {
            1
        }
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
        let bytes = u64::from(padded_row(width)) * u64::from(height);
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
        PipelineKey {
            stack_size: self.stack_size(options),
            workgroup: options.workgroup,
            method: options.method,
            count_rays: options.count_rays,
            sample_grid: sample_grid(options.samples),
            objects: self.scene.constants().map(|(_, n)| n as u32),
        }
    }

    fn pipeline(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<&wgpu::ComputePipeline> {
        let key = self.key(options);
        if !self.pipelines.contains_key(&key) {
            if !self.shaders.contains_key(&key.stack_size) {
                let module = gpu.shader("tracer", &compose(self.modules, key.stack_size))?;
                self.shaders.insert(key.stack_size, module);
            }
            let module = &self.shaders[&key.stack_size];
            let [x, y] = key.workgroup;
            let mut constants = vec![
                ("WORKGROUP_X", f64::from(x)),
                ("WORKGROUP_Y", f64::from(y)),
                key.method.constant(),
                ("COUNT_RAYS", f64::from(u8::from(key.count_rays))),
                ("SAMPLE_GRID", f64::from(key.sample_grid)),
            ];
            constants.extend(self.scene.constants());
            let pipeline = gpu.compute_pipeline("tracer", module, Some(&self.pipeline_layout), "main", &constants)?;
            self.pipelines.insert(key, pipeline);
        }
        Ok(&self.pipelines[&key])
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
            size: u64::from(padded_row(width)) * u64::from(height),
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
            size: u64::from(padded_row(width)) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tracer"),
            layout: &self.bind_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: self.uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::TextureView(&self.textures),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
                wgpu::BindGroupEntry {
                    binding: 4,
                    resource: wgpu::BindingResource::TextureView(&counts_view),
                },
            ],
        });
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

    /// Records the pink clear and the ray-tracing dispatch into `encoder`.
    pub fn encode(&mut self, gpu: &Gpu, encoder: &mut wgpu::CommandEncoder, options: &RenderOptions) -> Result<()> {
        self.ensure_target(gpu, options.width, options.height)?;
        let frame = Frame::new(options.max_depth, options.threshold, SEED);
        gpu.queue
            .write_buffer(&self.uniform, 0, bytemuck::bytes_of(&self.scene.uniform(frame)));
        let [wx, wy] = options.workgroup;
        // A handle (wgpu pipelines are reference-counted), so that `self` is free again.
        let pipeline = self.pipeline(gpu, options)?.clone();
        let target = self.target.as_ref().expect("ensure_target made it");
        let [r, g, b, a] = PINK.map(|c| f64::from(c) / 255.0);
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("pink clear"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target.view,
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
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("ray trace"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &target.bind_group, &[]);
        // Round up to whole workgroups; the shader skips the invocations past the edge.
        pass.dispatch_workgroups(target.width.div_ceil(wx), target.height.div_ceil(wy), 1);
        Ok(())
    }

    /// Traces the image and waits for the device: the render time, without the readback.
    pub fn dispatch(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<()> {
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("render") });
        self.encode(gpu, &mut encoder, options)?;
        gpu.queue.submit([encoder.finish()]);
        gpu.wait()?;
        gpu.check()
    }

    /// Copies the last render's image back to the CPU.
    pub fn read_back(&self, gpu: &Gpu) -> Result<RgbaImage> {
        let target = self
            .target
            .as_ref()
            .ok_or_else(|| Error::runtime("nothing has been rendered yet"))?;
        copy_out(gpu, &target.texture, &target.readback)
    }

    /// Whether the shader walks a ray tree with a stack (and so has a depth).
    pub fn uses_stack(&self) -> bool {
        self.uses_stack
    }

    /// The ray counts of the last render that counted rays (`RenderOptions::count_rays`; a render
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
        let raw = copy_out(gpu, &target.counts, &target.counts_readback)?.into_raw();
        Ok(bytemuck::pod_collect_to_vec(&raw))
    }

    /// Renders one image and reads it back.
    pub fn render(&mut self, gpu: &Gpu, options: &RenderOptions) -> Result<Rendered> {
        self.dispatch(gpu, options)?;
        let rays = if options.count_rays {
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

/// Reads any texture of 4 bytes per texel (RGBA8, BGRA8, R32) with COPY_SRC usage back to the
/// CPU, as it is stored.
pub fn read_texture(gpu: &Gpu, texture: &wgpu::Texture) -> Result<RgbaImage> {
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texture readback"),
        size: u64::from(padded_row(texture.width())) * u64::from(texture.height()),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    copy_out(gpu, texture, &buffer)
}

fn copy_out(gpu: &Gpu, texture: &wgpu::Texture, buffer: &wgpu::Buffer) -> Result<RgbaImage> {
    let (width, height) = (texture.width(), texture.height());
    let padded = padded_row(width);
    let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: None,
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu.queue.submit([encoder.finish()]);
    let pixels = gpu.read_buffer(buffer, |bytes| {
        let row = width as usize * 4;
        let mut pixels = Vec::with_capacity(row * height as usize);
        for padded in bytes.chunks_exact(padded as usize).take(height as usize) {
            pixels.extend_from_slice(&padded[..row]);
        }
        pixels
    })?;
    gpu.check()?;
    Ok(RgbaImage::from_raw(width, height, pixels).expect("the readback holds width x height pixels"))
}

/// The side of the sample grid for `samples` per pixel (rounded down to a square, at most
/// `MAX_SAMPLES`).
pub fn sample_grid(samples: u32) -> u32 {
    samples.clamp(1, MAX_SAMPLES).isqrt()
}

/// Rows of a texture-to-buffer copy start at multiples of 256 bytes.
fn padded_row(width: u32) -> u32 {
    (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
}

/// The scene's images as one texture array (a 1 x 1 white layer when it has none).
fn upload_layers(gpu: &Gpu, layers: &[RgbaImage]) -> Result<wgpu::TextureView> {
    let white = RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
    let layers: Vec<&RgbaImage> = if layers.is_empty() {
        vec![&white]
    } else {
        layers.iter().collect()
    };
    let (width, height) = layers[0].dimensions();
    if layers.iter().any(|l| l.dimensions() != (width, height)) {
        return Err(Error::runtime("texture layers differ in size"));
    }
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
