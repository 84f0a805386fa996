//! The seeded randomness and the gradient noise the images are made of.

use raystages::rng::{SplitMix64, mix64};

use super::lerp;

/// Hash of a lattice point under a seed.
pub(super) fn hash2(x: i32, y: i32, seed: u64) -> u64 {
    mix64(mix64(seed ^ u64::from(x as u32)) ^ u64::from(y as u32))
}

/// The top 24 bits of a hash as a float in [0, 1); exact in f32.
pub(super) fn unit(h: u64) -> f32 {
    (h >> 40) as f32 / (1u64 << 24) as f32
}

/// The seeded generator, for scattering stars.
pub(super) struct Rng(pub(super) SplitMix64);

impl Rng {
    pub(super) fn next_f32(&mut self) -> f32 {
        unit(self.0.next_u64())
    }
}

const D: f32 = std::f32::consts::FRAC_1_SQRT_2;
const GRADIENTS: [(f32, f32); 8] = [
    (1.0, 0.0),
    (-1.0, 0.0),
    (0.0, 1.0),
    (0.0, -1.0),
    (D, D),
    (-D, D),
    (D, -D),
    (-D, -D),
];

/// Lattice period large enough that an axis never wraps.
pub(super) const NO_WRAP: i32 = 1 << 20;

/// Gradient noise in about [-1, 1] on a lattice that repeats every `period` cells.
fn noise(x: f32, y: f32, period: (i32, i32), seed: u64) -> f32 {
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let corner = |dx: i32, dy: i32| {
        let ix = (x0 as i32 + dx).rem_euclid(period.0);
        let iy = (y0 as i32 + dy).rem_euclid(period.1);
        let (gx, gy) = GRADIENTS[(hash2(ix, iy, seed) & 7) as usize];
        gx * (fx - dx as f32) + gy * (fy - dy as f32)
    };
    let (u, v) = (fade(fx), fade(fy));
    let top = lerp(corner(0, 0), corner(1, 0), u);
    let bottom = lerp(corner(0, 1), corner(1, 1), u);
    lerp(top, bottom, v) * std::f32::consts::SQRT_2
}

/// Fractal Brownian motion: octaves of noise, each at double the frequency
/// and double the period, so a tileable base stays tileable.
pub(super) fn fbm(x: f32, y: f32, period: (i32, i32), octaves: u32, seed: u64) -> f32 {
    let (mut sum, mut amp, mut norm) = (0.0, 1.0, 0.0);
    for octave in 0..octaves {
        let f = 1 << octave;
        let p = (period.0.saturating_mul(f), period.1.saturating_mul(f));
        sum += amp * noise(x * f as f32, y * f as f32, p, seed + u64::from(octave));
        norm += amp;
        amp *= 0.5;
    }
    sum / norm
}

/// fBm over the unit square at `freq` lattice cells per side, tiling both ways.
pub(super) fn tiled(u: f32, v: f32, freq: i32, octaves: u32, seed: u64) -> f32 {
    let f = freq as f32;
    fbm(u * f, v * f, (freq, freq), octaves, seed)
}

/// Quintic fade: zero first and second derivative at lattice points.
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}
