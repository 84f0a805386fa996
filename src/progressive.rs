//! Images that converge: while nothing changes, the window and the page trace the view again,
//! one more sample per pixel each frame, and show the mean (up to [`MAX_SAMPLES`]). The first
//! sample is the lecture's ray through the pixel's corner, the image the checks compare; each
//! later one moves every pixel's ray to a seeded point of its own stratum of an 8 x 8 grid, by
//! shearing the camera, so the lecture's shader traces it unchanged.

use glam::{Mat4, Vec4};
use image::RgbaImage;

use crate::settings::{MAX_SAMPLES, SEED};

/// Where in its pixel sample `n` (0 to 63) puts every ray, in pixels from the pixel's corner.
/// Sample 0 is the corner, the lecture's ray. The others are Christensen, Kensler and Kilpatrick's
/// progressive jittered sequence ("Progressive multi-jittered sample sequences", 2018): the
/// first 4 fall one in each quarter of the pixel, the first 16 one in each sixteenth, all 64 one
/// in each cell of an 8 x 8 grid, each at a seeded point of its cell.
pub fn offset(n: u32) -> (f32, f32) {
    static OFFSETS: std::sync::OnceLock<Vec<(f32, f32)>> = std::sync::OnceLock::new();
    OFFSETS.get_or_init(progressive_jittered)[(n % MAX_SAMPLES) as usize]
}

/// The sequence: each level halves the cells, and each sample of the level before gets three
/// more, in the other three quarters of its cell (the diagonal one first), at seeded points.
fn progressive_jittered() -> Vec<(f32, f32)> {
    let mut rng = crate::rng::SplitMix64(u64::from(SEED));
    let mut samples = vec![(0.0f64, 0.0f64)];
    let mut cells = 1.0;
    while samples.len() < MAX_SAMPLES as usize {
        let quarter = 0.5 / cells;
        let mut added: [Vec<(f64, f64)>; 3] = Default::default();
        for &(x, y) in &samples {
            // The sample's cell, and which of its quarters it is in.
            let (cx, cy) = ((x * cells).floor(), (y * cells).floor());
            let (qx, qy) = (
                (x * 2.0 * cells).floor() - 2.0 * cx,
                (y * 2.0 * cells).floor() - 2.0 * cy,
            );
            for (k, (ox, oy)) in [(1.0 - qx, 1.0 - qy), (1.0 - qx, qy), (qx, 1.0 - qy)]
                .into_iter()
                .enumerate()
            {
                // 16 bits, as the shader's own jitter: every offset is exact in f32, and under 1.
                let mut jitter = || (rng.next_u64() >> 48) as f64 / 65536.0;
                let (jx, jy) = (jitter(), jitter());
                added[k].push(((2.0 * cx + ox + jx) * quarter, (2.0 * cy + oy + jy) * quarter));
            }
        }
        samples.extend(added.into_iter().flatten());
        cells *= 2.0;
    }
    samples.iter().map(|&(x, y)| (x as f32, y as f32)).collect()
}

/// The camera whose every pixel's ray is the given camera's at `offset` in that pixel, as
/// `primary_ray` in `camera.wgsl` takes it (in pixels from the corner, x right and y up): the
/// image plane (z = -1 in the camera's space) slid by 2 offset / h, a shear that leaves the
/// pinhole where it is.
pub fn jittered(world_from_camera: Mat4, (dx, dy): (f32, f32), height: u32) -> Mat4 {
    if (dx, dy) == (0.0, 0.0) {
        return world_from_camera;
    }
    let h = height as f32;
    // The sheared camera's direction (x, y, -1) is the given one's (x + 2 dx / h, y + 2 dy / h, -1).
    let shear = Mat4::from_cols(
        Vec4::X,
        Vec4::Y,
        Vec4::new(-2.0 * dx / h, -2.0 * dy / h, 1.0, 0.0),
        Vec4::W,
    );
    world_from_camera * shear
}

/// The mean of the samples traced so far, in f32, shown rounded to 8 bits.
#[derive(Clone, Debug)]
pub struct Accumulator {
    sum: Vec<f32>,
    samples: u32,
    width: u32,
    height: u32,
}

impl Accumulator {
    /// Starts from the first sample's image.
    pub fn new(first: &RgbaImage) -> Accumulator {
        Accumulator {
            sum: first.as_raw().iter().map(|&b| f32::from(b)).collect(),
            samples: 1,
            width: first.width(),
            height: first.height(),
        }
    }

    pub fn add(&mut self, image: &RgbaImage) {
        for (s, &b) in self.sum.iter_mut().zip(image.as_raw()) {
            *s += f32::from(b);
        }
        self.samples += 1;
    }

    pub fn samples(&self) -> u32 {
        self.samples
    }

    pub fn image(&self) -> RgbaImage {
        let n = self.samples as f32;
        let bytes = self.sum.iter().map(|&s| (s / n).round() as u8).collect();
        RgbaImage::from_raw(self.width, self.height, bytes).expect("the size it was made with")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The mean of 8-bit samples, rounded to the nearest step: (10 + 11) / 2 = 10.5 shows as 11,
    /// (10 + 10 + 11) / 3 = 10.33 as 10.
    #[test]
    fn the_mean_rounds_to_the_nearest_step() {
        let pixel = |v: u8| RgbaImage::from_pixel(1, 1, image::Rgba([v, 0, 255, 255]));
        let mut mean = Accumulator::new(&pixel(10));
        mean.add(&pixel(11));
        assert_eq!((mean.samples(), mean.image().get_pixel(0, 0).0), (2, [11, 0, 255, 255]));
        mean.add(&pixel(10));
        assert_eq!(mean.image().get_pixel(0, 0).0[0], 10);
    }

    /// Past the corner, the samples are jittered inside their cells, not on the grid's lines.
    #[test]
    fn the_later_samples_are_off_the_grid() {
        let on_grid = (1..MAX_SAMPLES)
            .filter(|&n| {
                let (x, y) = offset(n);
                (x * 8.0).fract() == 0.0 || (y * 8.0).fract() == 0.0
            })
            .count();
        assert_eq!(on_grid, 0);
    }
}
