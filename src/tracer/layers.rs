//! The scene's images as the shader samples them: one texture array, padded so that every
//! backend sees an array.

use image::RgbaImage;
use wgpu::util::DeviceExt;

use crate::error::{Error, Result};
use crate::gpu::Gpu;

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
pub(super) fn upload_layers(gpu: &Gpu, layers: &[RgbaImage]) -> Result<wgpu::TextureView> {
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
