//! Ports camera.wgsl: the primary ray, the pixel's samples and their seeded jitter.

use super::CpuTracer;
use super::ray::{Ray, Tally};
use crate::reference::real::{M4, Real, V3, c};

/// `primary_ray`, `offset` in pixels from the pixel's corner.
pub(in crate::reference) fn camera_ray<T: Real>(
    m: &M4<T>,
    px: u32,
    py: u32,
    width: u32,
    height: u32,
    offset: (T, T),
) -> Ray<T> {
    let w = c::<T>(f64::from(width));
    let h = c::<T>(f64::from(height));
    // The lecture's mapping has no half-pixel offset; row 0 is the top, so y counts up from the
    // last row; x is scaled by the aspect ratio.
    let x = (c::<T>(2.0) * (c::<T>(f64::from(px)) + offset.0) / w - c(1.0)) * (w / h);
    let y = c::<T>(2.0) * (c::<T>(f64::from(height - 1 - py)) + offset.1) / h - c(1.0);
    Ray {
        origin: m.mul(V3::splat(c(0.0)), c(1.0)),
        dir: m.mul(V3::new(x, y, c(-1.0)), c(0.0)).normalize(),
    }
}

impl<T: Real> CpuTracer<'_, T> {
    /// `pixel_color`: the mean of the pixel's samples' rays.
    pub(super) fn pixel_color(&self, px: u32, py: u32, width: u32, height: u32, tally: &mut Tally<T>) -> V3<T> {
        let mut color = V3::splat(c(0.0));
        for sy in 0..self.jitter.grid {
            for sx in 0..self.jitter.grid {
                let offset = self.sample_offset(px, py, sx, sy);
                color = color + self.raytrace(camera_ray(&self.camera, px, py, width, height, offset), tally);
            }
        }
        color / c::<T>(f64::from(self.jitter.grid * self.jitter.grid))
    }

    /// Where in the pixel sample (sx, sy) of the grid falls: a seeded random point in its stratum.
    fn sample_offset(&self, px: u32, py: u32, sx: u32, sy: u32) -> (T, T) {
        if self.jitter.grid == 1 {
            return (c(0.0), c(0.0));
        }
        let h = hash(hash(hash(px ^ self.jitter.seed) ^ py) ^ (sy * self.jitter.grid + sx));
        let jitter = |bits: u32| c::<T>(f64::from(bits)) / c(65536.0);
        let grid = c::<T>(f64::from(self.jitter.grid));
        (
            (c::<T>(f64::from(sx)) + jitter(h & 0xffff)) / grid,
            (c::<T>(f64::from(sy)) + jitter(h >> 16)) / grid,
        )
    }
}

/// `hash`: the "lowbias32" integer hash.
fn hash(x: u32) -> u32 {
    let mut h = x;
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    h
}
