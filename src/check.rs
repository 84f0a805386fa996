//! The check against the lecture's image: each stage's image is locked by a snapshot in
//! `snapshots/`, exact on lavapipe (the adapter the snapshots were made on) and under a measured
//! tolerance elsewhere. The window (away from an exercise) and the tests compare a render with it
//! the same way, at the view the snapshot was made at; an exercise is checked beside the course's
//! own module instead ([`crate::exercise::judge`]).

use std::path::PathBuf;

use image::RgbaImage;

use crate::error::{Error, Result};
use crate::settings::RenderOptions;
use crate::stage::Stage;
use crate::tolerance::{self, FAR_OFF, Tolerance, channel_limit};

/// What a comparison found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Check {
    /// Pixels that differ: in any channel when exact, past [`channel_limit`] under a tolerance.
    pub differing: usize,
    /// The largest channel difference anywhere.
    pub largest: u8,
    pub tolerance: Option<Tolerance>,
}

impl Check {
    /// `actual` against the snapshot `expected`, exact or under `tolerance`.
    pub fn new(expected: &RgbaImage, actual: &RgbaImage, tolerance: Option<Tolerance>) -> Check {
        let limit = channel_limit(tolerance);
        if expected.dimensions() != actual.dimensions() {
            return Check {
                differing: (actual.width() * actual.height()) as usize,
                largest: u8::MAX,
                tolerance,
            };
        }
        Check {
            differing: tolerance::count_differing(expected, actual, limit),
            largest: tolerance::largest_difference(expected, actual),
            tolerance,
        }
    }

    /// Whether the render is the lecture's image.
    pub fn passes(&self) -> bool {
        match self.tolerance {
            None => self.differing == 0,
            Some(t) => self.differing <= t.pixels && self.largest <= t.channel,
        }
    }
}

impl std::fmt::Display for Check {
    /// "matches the lecture's image", or "1234 pixels differ (largest difference 255/255)",
    /// with the tolerance where there is one.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.passes() {
            write!(f, "matches the lecture's image")?;
        } else {
            let s = if self.differing == 1 { "" } else { "s" };
            write!(
                f,
                "{} pixel{s} differ{} (largest difference {}/255)",
                self.differing,
                if self.differing == 1 { "s" } else { "" },
                self.largest
            )?;
        }
        match self.tolerance {
            Some(t) if t.pixels == 0 && t.channel == 0 => {
                write!(f, " (exact, as the tests hold {} to)", t.measured_on)?
            }
            Some(t) => write!(
                f,
                " (checked as the tests hold {} to: at most {} pixels more than {}/255 off, none more than {}/255)",
                t.measured_on, t.pixels, FAR_OFF, t.channel
            )?,
            None => {}
        }
        Ok(())
    }
}

/// The snapshot of a stage's scene: `stage4`, or `stage10-mirrors` for a scene other than the
/// first, as the stage's default output file is named.
pub fn snapshot_name(stage: &Stage, scene: &str) -> String {
    stage.default_output(scene).trim_end_matches(".png").to_string()
}

/// Where the snapshot `name` is: this checkout's `snapshots/<name>.snap.png`.
pub fn snapshot_path(name: &str) -> PathBuf {
    crate::paths::snapshots().join(format!("{name}.snap.png"))
}

/// The snapshot `name`, as the binaries read it from the checkout, as they read `assets/`.
pub fn snapshot(name: &str) -> Result<RgbaImage> {
    let path = snapshot_path(name);
    let image = image::open(&path).map_err(|e| {
        Error::runtime(format!(
            "no snapshot to check against at {} ({e}); the check reads this checkout's snapshots/",
            path.display()
        ))
    })?;
    Ok(image.into_rgba8())
}

/// The render options the snapshot of `stage`'s scene `scene` was made with: the lecture's size,
/// method and single sample, at the scene's own depth.
pub fn snapshot_options(stage: &Stage, scene: &str) -> RenderOptions {
    RenderOptions {
        max_depth: stage.scene(scene).map_or(1, |s| s.depth),
        ..RenderOptions::default()
    }
}

/// The difference view: the render dimmed to a third, with every differing pixel (as
/// [`Check`] counts them) in bright magenta.
pub fn difference_view(expected: &RgbaImage, actual: &RgbaImage, tolerance: Option<Tolerance>) -> RgbaImage {
    if expected.dimensions() != actual.dimensions() {
        return RgbaImage::from_pixel(actual.width(), actual.height(), image::Rgba([255, 0, 255, 255]));
    }
    crate::exercise::where_line::difference_view(expected, actual, channel_limit(tolerance))
}
