//! What the window says of the image it traced: the check against the lecture's image at the
//! lecture's view, the count of what moving the scene changed away from home, and D's
//! difference view.

use super::state::{State, upload};
use crate::check::{self, Check};
use crate::error::Result;
use crate::placement;
use crate::scene::Light;
use crate::scenes::Sky;
use crate::settings::RenderOptions;
use crate::tracer::Tracer;

/// The lecture's image of the stage's scene, and the view it was made at.
pub(super) struct Lecture {
    pub(super) image: image::RgbaImage,
    pub(super) tolerance: Option<check::Tolerance>,
    /// The render options and the light of the snapshot's view.
    pub(super) options: RenderOptions,
    pub(super) light: Light,
}

impl State {
    /// The check's line for the image just traced: against the lecture's image at its view, or
    /// how to get back to that view. Keeps the difference view for D.
    pub(super) fn check(&mut self) -> Result<String> {
        if !self.placement.is_home() {
            // A failure to compare is said in the line; the window and its image stay.
            return Ok(self.moved().unwrap_or_else(|e| {
                self.forget_home();
                format!("{}: not compared with home ({e})", self.placement.describe())
            }));
        }
        // Under --exercise the check is the exercise's, in its own setups.
        if let Some(exercise) = &self.exercise {
            return Ok(exercise.line());
        }
        let Some(lecture) = &self.lecture else {
            return Ok("no lecture's image to check against".to_string());
        };
        self.difference = None;
        self.checked = None;
        if let Some(watching) = self.watch.as_ref().filter(|w| !w.traced) {
            return Ok(format!(
                "not checked: {} does not compile yet, and this is the course's image",
                watching.watched.dir.display()
            ));
        }
        if (self.options.width, self.options.height) != (lecture.options.width, lecture.options.height) {
            return Ok(format!(
                "the lecture's image is {} x {}: size the window so to check",
                lecture.options.width, lecture.options.height
            ));
        }
        let at_view = self.options == lecture.options
            && self.home.light == lecture.light
            && self.orbit == self.home_orbit
            && self.sky == Sky::Sea;
        if !at_view {
            return Ok("off the lecture's view: R goes back to it, and the check".to_string());
        }
        let image = self.tracer.read_back(&self.gpu)?;
        let result = Check::new(&lecture.image, &image, lecture.tolerance);
        self.checked = Some(image);
        if self.show_difference {
            self.make_difference();
        }
        Ok(result.to_string())
    }

    /// Away from home: how many pixels of the image just traced differ from the same view, by
    /// the same method, traced at home.
    fn moved(&mut self) -> Result<String> {
        self.difference = None;
        self.checked = None;
        let scene = self.at_home();
        let home = match &mut self.home_tracer {
            Some(tracer) => tracer,
            None => {
                // The texts the window traces, which compiled (the last read may not have).
                let mut tracer = Tracer::new(&self.gpu, self.tracer.modules(), scene.clone(), &self.layers)?;
                if let Some(texts) = self.tracer.texts() {
                    tracer.set_texts(texts.to_vec(), &self.options)?;
                }
                self.home_tracer.insert(tracer)
            }
        };
        home.set_scene(scene)?;
        if !home.is_compiled(&self.options) {
            // Compiled off the loop, as the window's own pipelines are; then traced again.
            self.compile_home_in_background();
            return Ok(format!(
                "{}: counting what moving changed once the view at home compiles",
                self.placement.describe()
            ));
        }
        let at_home = home.render(&self.gpu, &self.options)?.image;
        let image = self.tracer.read_back(&self.gpu)?;
        Ok(format!(
            "{}: {} (R goes back, and to the check)",
            self.placement.describe(),
            placement::moved_line(&at_home, &image)
        ))
    }

    /// The difference view of the last image checked, as a texture for the display.
    pub(super) fn make_difference(&mut self) {
        if let (Some(lecture), Some(image)) = (&self.lecture, &self.checked) {
            let view = check::difference_view(&lecture.image, image, lecture.tolerance);
            self.difference = Some(upload(&self.gpu, &view, "difference view"));
        }
    }

    /// D: the difference view in place of the image, or back.
    pub(super) fn toggle_difference(&mut self) {
        self.show_difference = !self.show_difference;
        if self.show_difference {
            self.make_difference();
        }
        if self.show_difference && self.difference.is_none() {
            self.status = Some("D shows the difference at the lecture's view only: press R".to_string());
            self.show_difference = false;
            self.show_title();
        }
        self.window.request_redraw();
    }
}
