//! The render pipeline that shows the traced texture in the window: one full-screen triangle,
//! as the lecture's display program does.

use crate::error::Result;
use crate::gpu::Gpu;
use crate::shader;

pub struct Display {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl Display {
    pub fn new(gpu: &Gpu, format: wgpu::TextureFormat) -> Result<Display> {
        let module = gpu.shader("display", &shader::compose("", &[shader::DISPLAY]))?;
        let pipeline = gpu.scoped("the display pipeline could not be made", |d| {
            d.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("display"),
                layout: None,
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(format.into())],
                }),
                multiview_mask: None,
                cache: None,
            })
        })?;
        let layout = pipeline.get_bind_group_layout(0);
        Ok(Display { pipeline, layout })
    }

    pub fn draw(
        &self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        image: &wgpu::TextureView,
        target: &wgpu::TextureView,
    ) {
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("display"),
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(image),
            }],
        });
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("display"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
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
            // COPY_SRC: read back for --screenshot where the surface can't be (GL).
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        image.as_raw(),
    )
}

/// `image` into `texture`, uploaded anew where the sizes differ.
pub(super) fn replace(gpu: &Gpu, texture: &mut Option<wgpu::Texture>, image: &image::RgbaImage, label: &str) {
    match texture {
        Some(t) if (t.width(), t.height()) == image.dimensions() => gpu.queue.write_texture(
            t.as_image_copy(),
            image.as_raw(),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * image.width()),
                rows_per_image: None,
            },
            t.size(),
        ),
        _ => *texture = Some(upload(gpu, image, label)),
    }
}
