//! The GPU context: instance, adapter, device and queue, headless or for a window, and reading
//! buffers and textures back to the CPU.
//!
//! It honours `WGPU_BACKEND` (vulkan, gl, metal, dx12; comma-separated), `WGPU_ADAPTER_NAME`
//! (a substring of the adapter's name) and `WGPU_POWER_PREF` (low or high), and turns every
//! failure, validation errors included, into an [`Error`] rather than a panic.

use std::sync::{Arc, Mutex};

use image::RgbaImage;

use crate::error::{Error, Result};

/// How to get an adapter on a machine without a GPU.
pub const NO_ADAPTER_HINT: &str =
    "on Linux without a GPU, install a software Vulkan driver: apt-get install mesa-vulkan-drivers";

pub struct Gpu {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// Validation errors that no error scope caught; see [`Gpu::check`].
    uncaptured: Arc<Mutex<Vec<String>>>,
}

impl Gpu {
    /// A device with no window.
    pub fn headless() -> Result<Gpu> {
        let instance = wgpu::Instance::new(instance_descriptor(None)?);
        pollster::block_on(Self::with_instance(instance, None))
    }

    /// A device with no window on one of `backends` (the environment's other settings apply).
    pub fn headless_on(backends: wgpu::Backends) -> Result<Gpu> {
        let mut desc = instance_descriptor(None)?;
        desc.backends = backends;
        pollster::block_on(Self::with_instance(wgpu::Instance::new(desc), None))
    }

    /// A device on `instance` that can present to `surface`, if one is given.
    pub async fn with_instance(instance: wgpu::Instance, surface: Option<&wgpu::Surface<'_>>) -> Result<Gpu> {
        let adapter = choose_adapter(&instance, surface).await?;
        // Ask for everything the adapter offers, so that the size checks below are the adapter's.
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("raystages"),
                required_features: wgpu::Features::empty(),
                required_limits: adapter.limits(),
                experimental_features: wgpu::ExperimentalFeatures::disabled(),
                memory_hints: wgpu::MemoryHints::Performance,
                trace: wgpu::Trace::Off,
            })
            .await
            .map_err(|e| Error::runtime(format!("could not open the GPU device: {e}")))?;
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut errors) = sink.lock() {
                errors.push(one_line(&e.to_string()));
            }
        }));
        Ok(Gpu {
            instance,
            adapter,
            device,
            queue,
            uncaptured,
        })
    }

    pub fn info(&self) -> wgpu::AdapterInfo {
        self.adapter.get_info()
    }

    /// "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub fn describe(&self) -> String {
        describe(&self.info())
    }

    /// The adapter that the committed snapshots were made on: Mesa's lavapipe through Vulkan.
    pub fn is_reference(&self) -> bool {
        let info = self.info();
        info.backend == wgpu::Backend::Vulkan && info.name.contains("llvmpipe")
    }

    /// A line to print when the adapter is not the one the course's images were made on: on
    /// OpenGL the images differ a little (the README says how much), and Vulkan is one install away.
    pub fn backend_note(&self) -> Option<String> {
        (self.info().backend == wgpu::Backend::Gl).then(|| {
            format!(
                "note: running on OpenGL ({}); images differ slightly from the course's, which are made on Vulkan ({NO_ADAPTER_HINT})",
                self.info().name
            )
        })
    }

    /// Fails with the first validation error that no error scope caught since the last check.
    pub fn check(&self) -> Result<()> {
        let mut errors = self
            .uncaptured
            .lock()
            .map_err(|_| Error::runtime("GPU error log poisoned"))?;
        match errors.drain(..).next() {
            Some(e) => Err(Error::runtime(format!("GPU validation error: {e}"))),
            None => Ok(()),
        }
    }

    /// Runs `create` inside a validation error scope and reports what it caught.
    pub fn scoped<T>(&self, what: &str, create: impl FnOnce(&wgpu::Device) -> T) -> Result<T> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = create(&self.device);
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(Error::runtime(format!("{what}: {}", one_line(&e.to_string())))),
            None => Ok(value),
        }
    }

    /// Validates `composed` with naga (whose message names the module and line, where wgpu's
    /// would name only a line of the joined text) and compiles it.
    pub fn shader(&self, label: &str, composed: &crate::shader::Composed) -> Result<wgpu::ShaderModule> {
        Ok(self.shader_and_ir(label, composed)?.0)
    }

    /// [`Gpu::shader`], and naga's module of it, for a caller that reads the shader's own
    /// declarations (bindings, workgroup size) without parsing it again.
    pub fn shader_and_ir(
        &self,
        label: &str,
        composed: &crate::shader::Composed,
    ) -> Result<(wgpu::ShaderModule, naga::Module)> {
        let (ir, _) = composed.validate()?;
        // wgpu otherwise counts every loop's turns, which costs stage 10's stack loop a
        // measurable share of its time (docs/speed.md, rule 11).
        let checks = wgpu::ShaderRuntimeChecks {
            force_loop_bounding: !composed.loops_end(),
            ..wgpu::ShaderRuntimeChecks::checked()
        };
        let module = self.scoped(&format!("the {label} shader did not compile"), |d| {
            let desc = wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(composed.source.as_str().into()),
            };
            // SAFETY: only the loop counter is left out, and only where `Composed::loops_end`
            // says every loop ends: the built-in modules' loops run over bounded counts, and an
            // edited text (`--watch`, `--exercise`) keeps its counters. Bounds checks stay on.
            unsafe { d.create_shader_module_trusted(desc, checks) }
        })?;
        Ok((module, ir))
    }

    /// A compute pipeline for `entry` in `module`; `layout` None lets wgpu derive it.
    pub fn compute_pipeline(
        &self,
        label: &str,
        module: &wgpu::ShaderModule,
        layout: Option<&wgpu::PipelineLayout>,
        entry: &str,
        constants: &[(&str, f64)],
    ) -> Result<wgpu::ComputePipeline> {
        self.scoped(&format!("the {label} compute pipeline could not be made"), |d| {
            d.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout,
                module,
                entry_point: Some(entry),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants,
                    ..Default::default()
                },
                cache: None,
            })
        })
    }

    /// Maps `buffer` (MAP_READ, its copy already submitted), waits, and reads it with `read`.
    pub fn read_buffer<T>(&self, buffer: &wgpu::Buffer, read: impl FnOnce(&[u8]) -> T) -> Result<T> {
        let (sender, receiver) = std::sync::mpsc::channel();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r);
        });
        self.wait()?;
        receiver
            .recv()
            .map_err(|_| Error::runtime("the readback was dropped"))?
            .map_err(|e| Error::runtime(format!("could not read back from the GPU: {e}")))?;
        let value = {
            let view = buffer
                .slice(..)
                .get_mapped_range()
                .map_err(|e| Error::runtime(format!("could not map the readback: {e}")))?;
            read(&view)
        };
        buffer.unmap();
        Ok(value)
    }

    /// Reads any texture of 4 bytes per texel (RGBA8, BGRA8, R32) with COPY_SRC usage back to the
    /// CPU, as it is stored.
    pub fn read_texture(&self, texture: &wgpu::Texture) -> Result<RgbaImage> {
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("texture readback"),
            size: u64::from(padded_row(texture.width())) * u64::from(texture.height()),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        self.copy_out(texture, &buffer)
    }

    /// Copies `texture` (4 bytes per texel, COPY_SRC) into `buffer` (MAP_READ, at least
    /// [`padded_row`] x height bytes) and reads it back, without the rows' padding.
    pub fn copy_out(&self, texture: &wgpu::Texture, buffer: &wgpu::Buffer) -> Result<RgbaImage> {
        let (width, height) = (texture.width(), texture.height());
        let padded = padded_row(width);
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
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
        self.queue.submit([encoder.finish()]);
        let pixels = self.read_buffer(buffer, |bytes| {
            let row = width as usize * 4;
            let mut pixels = Vec::with_capacity(row * height as usize);
            for padded in bytes.chunks_exact(padded as usize).take(height as usize) {
                pixels.extend_from_slice(&padded[..row]);
            }
            pixels
        })?;
        self.check()?;
        Ok(RgbaImage::from_raw(width, height, pixels).expect("the readback holds width x height pixels"))
    }

    /// Waits for all submitted work.
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| Error::runtime(format!("waiting for the GPU failed: {e}")))
    }
}

/// Rows of a texture-to-buffer copy start at multiples of 256 bytes.
pub fn padded_row(width: u32) -> u32 {
    (width * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
}

/// The instance settings, from the environment; `WGPU_BACKEND` is checked here so that a typo
/// is an error rather than wgpu's silent "no backend".
pub fn instance_descriptor(
    display: Option<Box<dyn wgpu::wgt::WgpuHasDisplayHandle>>,
) -> Result<wgpu::InstanceDescriptor> {
    let mut desc = match display {
        Some(d) => wgpu::InstanceDescriptor::new_with_display_handle_from_env(d),
        None => wgpu::InstanceDescriptor::new_without_display_handle_from_env(),
    };
    if let Ok(list) = std::env::var("WGPU_BACKEND") {
        desc.backends = parse_backends(&list)?;
    }
    Ok(desc)
}

fn parse_backends(list: &str) -> Result<wgpu::Backends> {
    let mut backends = wgpu::Backends::empty();
    for name in list.split(',').map(str::trim) {
        backends |= match name.to_lowercase().as_str() {
            "vulkan" | "vk" => wgpu::Backends::VULKAN,
            "gl" | "gles" | "opengl" => wgpu::Backends::GL,
            "metal" | "mtl" => wgpu::Backends::METAL,
            "dx12" | "d3d12" => wgpu::Backends::DX12,
            _ => {
                return Err(Error::usage(format!(
                    "WGPU_BACKEND={list:?} names an unknown backend {name:?}; use vulkan, gl, metal or dx12"
                )));
            }
        };
    }
    Ok(backends)
}

/// An adapter's name and backend, as `Gpu::describe` prints them.
fn describe(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?})", info.name, info.backend)
}

async fn choose_adapter(instance: &wgpu::Instance, surface: Option<&wgpu::Surface<'_>>) -> Result<wgpu::Adapter> {
    if let Ok(wanted) = std::env::var("WGPU_ADAPTER_NAME") {
        let adapters = instance.enumerate_adapters(wgpu::Backends::all()).await;
        let names: Vec<String> = adapters.iter().map(|a| describe(&a.get_info())).collect();
        return adapters
            .into_iter()
            .filter(|a| surface.is_none_or(|s| a.is_surface_supported(s)))
            .find(|a| a.get_info().name.to_lowercase().contains(&wanted.to_lowercase()))
            .ok_or_else(|| {
                Error::runtime(format!(
                    "WGPU_ADAPTER_NAME={wanted:?} matches no adapter (found: {}); unset it or pick one of those",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ))
            });
    }
    instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
            compatible_surface: surface,
            ..Default::default()
        })
        .await
        .map_err(|_| Error::runtime(format!("no GPU adapter found; {NO_ADAPTER_HINT}")))
}

/// wgpu's messages run over several lines; we print one.
pub(crate) fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}
