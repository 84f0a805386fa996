//! `--converge`: while nothing changes, one more sample of the same view a frame, its camera
//! sheared to the sample's offset in every pixel ([`crate::progressive`]), and the mean shown.

use image::RgbaImage;

use super::display;
use crate::error::Result;
use crate::gpu::Gpu;
use crate::progressive::{self, Accumulator};
use crate::settings::{MAX_SAMPLES, RenderOptions};
use crate::tracer::Tracer;

pub(super) struct Converge {
    /// `--converge`: the most samples per pixel to average.
    most: u32,
    /// The samples of this view so far, from its first frame on (with `--samples 1`).
    samples: Option<Accumulator>,
    /// Their mean, as the display shows it, from the second sample on.
    samples_texture: Option<wgpu::Texture>,
}

impl Converge {
    pub(super) fn new(most: u32) -> Converge {
        Converge {
            most,
            samples: None,
            samples_texture: None,
        }
    }

    /// A new view was traced: the samples start again, the first being that image, read back
    /// when the second is added.
    pub(super) fn restart(&mut self) {
        self.samples = None;
        self.samples_texture = None;
    }

    /// Whether the view is one the window converges, and holds fewer samples than `--converge`.
    pub(super) fn wants_more(&self, tracer: &Tracer, options: &RenderOptions) -> bool {
        options.samples == 1
            && tracer.output_view().is_some()
            && self.samples.as_ref().map_or(1, Accumulator::samples) < self.most.min(MAX_SAMPLES)
    }

    /// "12 samples": how many the image shown holds.
    pub(super) fn line(&self, options: &RenderOptions) -> String {
        let n = self.samples.as_ref().map_or(options.samples, Accumulator::samples);
        format!("{n} sample{}", if n == 1 { "" } else { "s" })
    }

    /// Traces the view's next sample and adds it to the mean.
    pub(super) fn add(&mut self, gpu: &Gpu, tracer: &mut Tracer, options: &RenderOptions) -> Result<()> {
        if self.samples.is_none() {
            self.samples = Some(Accumulator::new(&tracer.read_back(gpu)?));
        }
        let n = self.samples.as_ref().map_or(1, Accumulator::samples);
        let view = tracer.scene().clone();
        let mut scene = view.clone();
        scene.camera.world_from_camera =
            progressive::jittered(view.camera.world_from_camera, progressive::offset(n), options.height);
        tracer.set_scene(scene)?;
        // No ray counts: the title's are the first sample's.
        let traced = tracer.dispatch(gpu, options).and_then(|()| tracer.read_back(gpu));
        tracer.set_scene(view)?;
        let samples = self.samples.as_mut().expect("made above");
        samples.add(&traced?);
        display::replace(gpu, &mut self.samples_texture, &samples.image(), "the samples' mean");
        Ok(())
    }

    /// The mean as the display shows it, once there are two samples.
    pub(super) fn texture(&self) -> Option<&wgpu::Texture> {
        self.samples_texture.as_ref()
    }

    /// The image shown: the samples' mean, or the last one traced.
    pub(super) fn shown(&self, gpu: &Gpu, tracer: &Tracer) -> Result<RgbaImage> {
        match &self.samples {
            Some(samples) if samples.samples() > 1 => Ok(samples.image()),
            _ => tracer.read_back(gpu),
        }
    }
}
