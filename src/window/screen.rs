//! The window on the screen: its surface, configured for the traced image, and the display
//! pipeline that draws an image into it.

use std::sync::Arc;

use winit::dpi::PhysicalSize;
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

use super::display::Display;
use crate::error::{Error, Result};
use crate::gpu::{self, Gpu};

pub(super) struct Screen {
    pub(super) window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    display: Display,
}

impl Screen {
    /// Opens a window of `size` titled `name`, and the GPU that draws into it.
    pub(super) fn open(event_loop: &ActiveEventLoop, name: &str, size: PhysicalSize<u32>) -> Result<(Screen, Gpu)> {
        let attributes = Window::default_attributes().with_title(name).with_inner_size(size);
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| Error::runtime(format!("could not open a window: {e}")))?,
        );
        let instance = wgpu::Instance::new(gpu::instance_descriptor(Some(Box::new(
            event_loop.owned_display_handle(),
        )))?);
        let surface = instance
            .create_surface(Arc::clone(&window))
            .map_err(|e| Error::runtime(format!("could not draw into the window: {e}")))?;
        let gpu = pollster::block_on(Gpu::with_instance(instance, Some(&surface)))?;
        if let Some(note) = gpu.backend_note() {
            println!("{name}: {note}");
        }
        let caps = surface.get_capabilities(&gpu.adapter);
        // The image is stored as it is, with no gamma: show it that way, through a format that
        // is not sRGB-encoded, or it would look brighter than its PNG.
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| !f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| Error::runtime("the window's surface offers no format"))?;
        let size = window.inner_size();
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if caps.usages.contains(wgpu::TextureUsages::COPY_SRC) {
            // For --screenshot, which reads back exactly what was presented.
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let config = wgpu::SurfaceConfiguration {
            usage,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width,
            height: size.height,
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: wgpu::CompositeAlphaMode::Auto,
            view_formats: vec![],
        };
        if size.width > 0 && size.height > 0 {
            surface.configure(&gpu.device, &config);
        }
        let display = Display::new(&gpu, format)?;
        let screen = Screen {
            window,
            surface,
            config,
            display,
        };
        Ok((screen, gpu))
    }

    /// The window's size in pixels.
    pub(super) fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// The surface at the window's new size; false for a minimised window, 0 x 0, which has
    /// nothing to configure or draw until it comes back.
    pub(super) fn resize(&mut self, gpu: &Gpu, size: PhysicalSize<u32>) -> bool {
        if size.width == 0 || size.height == 0 {
            return false;
        }
        self.config.width = size.width;
        self.config.height = size.height;
        self.surface.configure(&gpu.device, &self.config);
        true
    }

    /// The surface's next frame, or None when there is none to draw now (the surface was
    /// outdated or lost, and is made again for the next).
    pub(super) fn frame(&mut self, gpu: &Gpu) -> Result<Option<wgpu::SurfaceTexture>> {
        match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => Ok(Some(f)),
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => Ok(None),
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.surface.configure(&gpu.device, &self.config);
                self.window.request_redraw();
                Ok(None)
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                self.surface = gpu
                    .instance
                    .create_surface(Arc::clone(&self.window))
                    .map_err(|e| Error::runtime(format!("could not draw into the window again: {e}")))?;
                self.surface.configure(&gpu.device, &self.config);
                self.window.request_redraw();
                Ok(None)
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                Err(Error::runtime("the window's surface reported a validation error"))
            }
        }
    }

    /// Draws `image` into `frame`.
    pub(super) fn draw(&self, gpu: &Gpu, image: &wgpu::TextureView, frame: &wgpu::SurfaceTexture) {
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.display.draw(gpu, &mut encoder, image, &view);
        gpu.queue.submit([encoder.finish()]);
    }

    /// The frame about to be presented, read back, where the surface allows that.
    pub(super) fn screenshot(&self, gpu: &Gpu, frame: &wgpu::Texture) -> Result<Option<image::RgbaImage>> {
        if !self.config.usage.contains(wgpu::TextureUsages::COPY_SRC) {
            return Ok(None);
        }
        let mut image = gpu.read_texture(frame)?;
        if matches!(
            self.config.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for p in image.pixels_mut() {
                p.0.swap(0, 2);
            }
        }
        Ok(Some(image))
    }
}
