//! The check against the lecture's image: each stage's image is locked by a snapshot in
//! `snapshots/`, exact on lavapipe (the adapter the snapshots were made on) and under a measured
//! tolerance elsewhere. The window (away from an exercise) and the tests compare a render with it
//! the same way, at the view the snapshot was made at; an exercise is checked beside the course's
//! own module instead ([`crate::exercise::judge`]).

use std::path::PathBuf;

use image::RgbaImage;

use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::settings::RenderOptions;
use crate::stage::Stage;

/// How far a render may be from its snapshot off the reference adapter: the pixels with a
/// channel more than 10% of full scale off, and the largest channel difference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tolerance {
    pub pixels: usize,
    pub channel: u8,
    /// The backend it was measured on, for the line that says so.
    pub measured_on: &'static str,
}

/// A channel more than this far off counts a pixel as differing, under a tolerance.
pub const FAR_OFF: u8 = 25;

/// How far off a channel may be before its pixel counts as differing: not at all when exact,
/// else [`FAR_OFF`] or the tolerance's largest difference, whichever is less.
pub fn differs_past(tolerance: Option<Tolerance>) -> u8 {
    tolerance.map_or(0, |t| FAR_OFF.min(t.channel))
}

/// The tolerance the tests hold llvmpipe's OpenGL to, per snapshot (`tests/snapshots.rs` adds a
/// FLIP bound): stages 2-5 are identical; where a scene has the checkerboard floor, a few dozen
/// pixels on the squares' edges take the neighbouring square's colour.
pub fn opengl_tolerance(snapshot: &str) -> Option<Tolerance> {
    let (pixels, channel) = match snapshot {
        "stage2" | "stage3" | "stage4" | "stage5" | "stage4-robust" => (0, 0),
        "stage6" | "stage10-mirrors" | "stage10-cubes" => (0, 2),
        "stage7" => (90, 255),
        "stage8" => (80, 255),
        "stage9" => (70, 255),
        "stage10" | "stage10-robust" => (50, 255),
        "stage10-spheres" => (62, 255),
        _ => return None,
    };
    Some(Tolerance {
        pixels,
        channel,
        measured_on: "llvmpipe's OpenGL",
    })
}

/// The tolerance the browser tests hold SwiftShader's WebGPU (headless Chromium) to, per
/// snapshot (they add a FLIP bound): about twice the measured pixels and largest difference.
/// Textured surfaces differ by a few steps, SwiftShader's bilinear filter weighing the texels
/// with less precision; a few dozen pixels on the checkerboard's edges take the neighbour's
/// colour, as on OpenGL.
pub fn swiftshader_tolerance(snapshot: &str) -> Option<Tolerance> {
    let (pixels, channel) = match snapshot {
        "stage2" | "stage3" | "stage4" | "stage5" | "stage4-robust" => (0, 0),
        "stage6" => (0, 10),
        "stage7" => (90, 255),
        "stage8" => (80, 255),
        "stage9" => (70, 255),
        "stage10" => (50, 255),
        "stage10-mirrors" | "stage10-cubes" => (0, 2),
        "stage10-spheres" => (62, 255),
        _ => return None,
    };
    Some(Tolerance {
        pixels,
        channel,
        measured_on: "SwiftShader's WebGPU",
    })
}

/// Any other adapter (a learner's GPU): not measured on one yet, so a first guess of 1% of the
/// lecture's 512 x 512 pixels.
pub const OTHER_TOLERANCE: Tolerance = Tolerance {
    pixels: 2621,
    channel: u8::MAX,
    measured_on: "an adapter the course has not measured (a first guess)",
};

/// The check `gpu` gets for `snapshot`: exact (None) on the reference adapter.
pub fn tolerance(gpu: &Gpu, snapshot: &str) -> Option<Tolerance> {
    if gpu.is_reference() {
        return None;
    }
    let info = gpu.info();
    let gl = info.backend == wgpu::Backend::Gl && info.name.contains("llvmpipe");
    gl.then(|| opengl_tolerance(snapshot))
        .flatten()
        .or(Some(OTHER_TOLERANCE))
}

/// What a comparison found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Check {
    /// Pixels that differ: in any channel when exact, past [`differs_past`] under a tolerance.
    pub differing: usize,
    /// The largest channel difference anywhere.
    pub largest: u8,
    pub tolerance: Option<Tolerance>,
}

impl Check {
    /// `actual` against the snapshot `expected`, exact or under `tolerance`.
    pub fn new(expected: &RgbaImage, actual: &RgbaImage, tolerance: Option<Tolerance>) -> Check {
        let limit = differs_past(tolerance);
        let mut check = Check {
            differing: 0,
            largest: 0,
            tolerance,
        };
        if expected.dimensions() != actual.dimensions() {
            check.differing = (actual.width() * actual.height()) as usize;
            check.largest = u8::MAX;
            return check;
        }
        for (e, a) in expected.pixels().zip(actual.pixels()) {
            let most = e.0.iter().zip(a.0).map(|(&x, y)| x.abs_diff(y)).max().unwrap_or(0);
            check.largest = check.largest.max(most);
            if most > limit {
                check.differing += 1;
            }
        }
        check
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
    crate::exercise::where_line::difference_view(expected, actual, differs_past(tolerance))
}
