//! The check against the lecture's image, at the lecture's view, and D's difference view.

use std::path::Path;

use image::RgbaImage;

use super::display;
use super::view::View;
use crate::check::{self, Check};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::scene::Light;
use crate::settings::RenderOptions;
use crate::sky::Sky;
use crate::stage::Stage;
use crate::tracer::Tracer;

/// The lecture's image of the stage's scene, and the view it was made at.
pub(super) struct Lecture {
    pub(super) image: RgbaImage,
    pub(super) tolerance: Option<crate::tolerance::Tolerance>,
    /// The render options and the light of the snapshot's view.
    pub(super) options: RenderOptions,
    pub(super) light: Light,
}

impl Lecture {
    /// The stage's snapshot of `scene`, read from the checkout: a missing one is said in one
    /// line, and the check is off.
    pub(super) fn load(gpu: &Gpu, stage: &Stage, scene: &str, light: Light) -> Option<Lecture> {
        let name = check::snapshot_name(stage, scene);
        let image = check::snapshot(&name)
            .inspect_err(|e| eprintln!("{}: {e}; the check is off", stage.name))
            .ok()?;
        Some(Lecture {
            image,
            tolerance: crate::tolerance::for_gpu(gpu, &name),
            options: check::snapshot_options(stage, scene),
            light,
        })
    }
}

/// The check and its difference view.
pub(super) struct Checker {
    /// What the check compares with; None where there is no lecture's image to check against.
    pub(super) lecture: Option<Lecture>,
    /// The check's line after the last trace.
    pub(super) line: String,
    /// D: the difference view is shown in place of the image.
    show_difference: bool,
    /// The last image traced at the lecture's view, which D's difference view is made from.
    last_checked: Option<RgbaImage>,
    /// The difference view, as the display shows it: made only while D shows it.
    difference: Option<wgpu::Texture>,
}

impl Checker {
    pub(super) fn new(lecture: Option<Lecture>) -> Checker {
        Checker {
            lecture,
            line: String::new(),
            show_difference: false,
            last_checked: None,
            difference: None,
        }
    }

    /// Away from the lecture's image: nothing checked, nothing to show the difference of.
    pub(super) fn forget(&mut self) {
        self.difference = None;
        self.last_checked = None;
    }

    /// The line for the image `tracer` just traced of `view`: the check against the lecture's
    /// image at its view, or how to get back to that view. `untraced` is the watched folder
    /// whose texts do not compile yet, if so.
    pub(super) fn check(
        &mut self,
        gpu: &Gpu,
        tracer: &Tracer,
        view: &View,
        options: &RenderOptions,
        untraced: Option<&Path>,
    ) -> Result<String> {
        self.forget();
        let Some(lecture) = &self.lecture else {
            return Ok("no lecture's image to check against".to_string());
        };
        if let Some(dir) = untraced {
            return Ok(format!(
                "not checked: {} does not compile yet, and this is the course's image",
                dir.display()
            ));
        }
        if (options.width, options.height) != (lecture.options.width, lecture.options.height) {
            return Ok(format!(
                "the lecture's image is {} x {}: size the window so to check",
                lecture.options.width, lecture.options.height
            ));
        }
        let at_view = *options == lecture.options
            && view.home.light == lecture.light
            && view.orbit == view.home_orbit
            && view.sky == Sky::Sea;
        if !at_view {
            return Ok("off the lecture's view: R goes back to it, and the check".to_string());
        }
        let image = tracer.read_back(gpu)?;
        let result = Check::new(&lecture.image, &image, lecture.tolerance);
        self.last_checked = Some(image);
        if self.show_difference {
            self.make_difference(gpu);
        }
        Ok(result.to_string())
    }

    /// The difference view of the last image checked, as a texture for the display.
    fn make_difference(&mut self, gpu: &Gpu) {
        if let (Some(lecture), Some(image)) = (&self.lecture, &self.last_checked) {
            let view = check::difference_view(&lecture.image, image, lecture.tolerance);
            self.difference = Some(display::upload(gpu, &view, "difference view"));
        }
    }

    /// D: the difference view in place of the image, or back; the line to say where there is
    /// none to show.
    pub(super) fn toggle_difference(&mut self, gpu: &Gpu) -> Option<String> {
        self.show_difference = !self.show_difference;
        if self.show_difference {
            self.make_difference(gpu);
        }
        if self.show_difference && self.difference.is_none() {
            self.show_difference = false;
            return Some("D shows the difference at the lecture's view only: press R".to_string());
        }
        None
    }

    /// The difference view, while D shows it.
    pub(super) fn shown(&self) -> Option<&wgpu::Texture> {
        self.difference.as_ref().filter(|_| self.show_difference)
    }
}
