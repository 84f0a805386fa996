//! The image the shader traces into and the ray counts beside it, with their readback buffers:
//! made for one size, and made again when the size changes.

use super::Tracer;
use super::pipelines::{FORMAT, Resources};
use crate::error::{Error, Result};
use crate::gpu::{self, Gpu};

/// The lecture's clear colour, so that a pixel the shader never wrote shows.
pub const PINK: [u8; 4] = [250, 128, 255, 255];

/// The texture the shader draws into, and what reads it back; remade when the size changes.
pub(super) struct Target {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) view: wgpu::TextureView,
    pub(super) texture: wgpu::Texture,
    pub(super) readback: wgpu::Buffer,
    /// Rays traced per pixel (r32uint), and its readback.
    pub(super) counts: wgpu::Texture,
    pub(super) counts_readback: wgpu::Buffer,
    pub(super) bind_group: wgpu::BindGroup,
}

impl Tracer {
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

    /// Bytes of memory a render of `width` x `height` takes, GPU and CPU together: the image
    /// and the ray counts, each on the device, in its readback buffer and on the CPU.
    pub fn memory_needed(width: u32, height: u32) -> u64 {
        let texels = u64::from(width) * u64::from(height) * 4;
        let readback = u64::from(gpu::padded_row(width)) * u64::from(height);
        2 * (texels + readback + texels)
    }

    pub(super) fn ensure_target(&mut self, gpu: &Gpu, width: u32, height: u32) -> Result<()> {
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
