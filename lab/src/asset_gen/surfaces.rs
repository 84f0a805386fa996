//! The surfaces: the earth, brick, ice and the star field.

use image::RgbaImage;
use raystages::rng::SplitMix64;

use super::noise::{NO_WRAP, Rng, fbm, hash2, tiled, unit};
use super::{Rgb, SIZE, mix, pixel, scale, shade, smoothstep, uv};

// -------------------------------------------------------------------- earth

/// Equirectangular planet: x is longitude (noise wraps in x only), row 0 the north pole.
pub(super) fn earth() -> RgbaImage {
    const SEA_LEVEL: f32 = 0.06;
    shade(|x, y| {
        let (u, v) = uv(x, y);
        let lat = (2.0 * v - 1.0).abs(); // 0 at the equator, 1 at the poles
        // Half the frequency in y: the map spans 360° across but only 180° down.
        let at = |freq: i32, octaves: u32, seed: u64| {
            let f = freq as f32;
            fbm(u * f, v * f / 2.0, (freq, NO_WRAP), octaves, seed)
        };
        let height = at(4, 7, 1) - SEA_LEVEL;
        let cap = 0.83 + 0.3 * at(6, 5, 2);
        if lat > cap {
            let t = smoothstep(cap, cap + 0.04, lat);
            return mix([0.78, 0.84, 0.90], [0.97, 0.98, 1.0], t);
        }
        if height < 0.0 {
            let depth = smoothstep(0.0, 0.25, -height);
            return mix([0.10, 0.38, 0.62], [0.03, 0.11, 0.34], depth);
        }
        // Deserts favour the subtropics, around 30° from the equator.
        let band = (1.0 - (lat - 0.33).abs() * 5.0).max(0.0);
        let dry = at(6, 4, 3) + 0.4 * band;
        let rocky = smoothstep(0.02, 0.3, height);
        let land = mix([0.22, 0.45, 0.16], [0.44, 0.33, 0.20], rocky);
        let land = mix(land, [0.82, 0.70, 0.46], smoothstep(0.2, 0.4, dry));
        scale(land, 0.9 + 0.2 * at(32, 3, 4))
    })
}

// -------------------------------------------------------------------- brick

/// Running-bond brick wall: 8 courses of 4 bricks, every other course offset by half a brick.
pub(super) fn brick() -> RgbaImage {
    const ROW: u32 = SIZE / 8;
    const LEN: u32 = SIZE / 4;
    const MORTAR: u32 = 6;
    shade(|x, y| {
        let (u, v) = uv(x, y);
        let grain = tiled(u, v, 64, 3, 11);
        let row = y / ROW;
        let xs = (x + (row % 2) * LEN / 2) % SIZE;
        let (bx, by) = (xs % LEN, y % ROW);
        if bx < MORTAR || by < MORTAR {
            return scale([0.74, 0.73, 0.70], 1.0 + 0.08 * grain);
        }
        let h = hash2((xs / LEN) as i32, row as i32, 12);
        let tone = mix([0.58, 0.20, 0.13], [0.45, 0.27, 0.17], unit(h));
        // Darken a few pixels next to the mortar so each brick reads as raised.
        let edge = (bx - MORTAR).min(LEN - 1 - bx);
        let edge = edge.min(by - MORTAR).min(ROW - 1 - by);
        let bevel = 0.8 + 0.2 * smoothstep(0.0, 3.0, edge as f32);
        let blotch = tiled(u, v, 16, 3, 13);
        let brightness = 0.85 + 0.3 * unit(h >> 1) + 0.1 * blotch + 0.12 * grain;
        scale(tone, bevel * brightness)
    })
}

// ---------------------------------------------------------------------- ice

/// Pale ice: frosty fBm brightness with darker cracks along the zero lines of noise.
pub(super) fn ice() -> RgbaImage {
    shade(|x, y| {
        let (u, v) = uv(x, y);
        let frost = tiled(u, v, 8, 5, 21);
        let base = mix([0.66, 0.80, 0.92], [0.95, 0.98, 1.0], 0.5 + 0.8 * frost);
        let sparkle = 0.06 * tiled(u, v, 128, 2, 22);
        let crack = cracks(u, v);
        mix(base.map(|c| c + sparkle), [0.22, 0.42, 0.62], crack)
    })
}

/// Thin crack lines along the zero set of a few noise layers, of even width in pixels.
fn cracks(u: f32, v: f32) -> f32 {
    const PX: f32 = 1.0 / SIZE as f32;
    let mut strength: f32 = 0.0;
    for (i, (freq, width, weight)) in [(3, 2.2, 0.85), (7, 1.4, 0.6), (16, 0.9, 0.4)].into_iter().enumerate() {
        let n = |u: f32, v: f32| tiled(u, v, freq, 2, 23 + i as u64);
        let (n0, nx, ny) = (n(u, v), n(u + PX, v), n(u, v + PX));
        // |n| over its slope estimates the distance in pixels to the zero line.
        let (gx, gy) = (nx - n0, ny - n0);
        let slope = (gx * gx + gy * gy).sqrt().max(1e-6);
        let distance = n0.abs() / slope;
        strength = strength.max(weight * (1.0 - smoothstep(0.0, width, distance)));
    }
    strength
}

// -------------------------------------------------------------------- stars

/// Night sky: a faint nebula on near-black blue, with seeded stars of varied brightness.
pub(super) fn stars() -> RgbaImage {
    let mut sky: Vec<Rgb> = (0..SIZE * SIZE).map(|i| nebula(i % SIZE, i / SIZE)).collect();
    let mut rng = Rng(SplitMix64(41));
    for bright in (0..700).map(|i| i < 14) {
        let (x, y) = (rng.next_f32() * SIZE as f32, rng.next_f32() * SIZE as f32);
        let b = rng.next_f32();
        let tint = mix([1.0, 0.82, 0.65], [0.70, 0.80, 1.0], rng.next_f32());
        if bright {
            // A wide faint halo under a small hot core reads as a soft glow.
            splat(&mut sky, x, y, 3.0 + 3.0 * b, scale(tint, 0.3));
            splat(&mut sky, x, y, 1.0 + 0.6 * b, scale(tint, 1.5));
        } else {
            let gain = 0.25 + 0.9 * b * b * b;
            splat(&mut sky, x, y, 0.45 + 0.35 * b, scale(tint, gain));
        }
    }
    RgbaImage::from_fn(SIZE, SIZE, |x, y| pixel(sky[(y * SIZE + x) as usize]))
}

fn nebula(x: u32, y: u32) -> Rgb {
    let (u, v) = uv(x, y);
    let violet = smoothstep(0.05, 0.6, tiled(u, v, 3, 6, 42));
    let teal = smoothstep(0.15, 0.6, tiled(u, v, 4, 6, 43));
    let base = [0.008, 0.012, 0.035];
    std::array::from_fn(|i| base[i] + violet * [0.13, 0.03, 0.16][i] + teal * [0.0, 0.07, 0.10][i])
}

/// Adds a soft round star with a rational falloff (no `exp`) that wraps at the edges.
fn splat(sky: &mut [Rgb], cx: f32, cy: f32, radius: f32, colour: Rgb) {
    let reach = (radius * 5.0).ceil() as i32;
    for dy in -reach..=reach {
        for dx in -reach..=reach {
            let (px, py) = (cx.floor() as i32 + dx, cy.floor() as i32 + dy);
            let (ox, oy) = (px as f32 + 0.5 - cx, py as f32 + 0.5 - cy);
            let q = 1.0 + (ox * ox + oy * oy) / (radius * radius);
            let w = 1.0 / (q * q);
            let i = (py.rem_euclid(SIZE as i32) * SIZE as i32 + px.rem_euclid(SIZE as i32)) as usize;
            sky[i] = std::array::from_fn(|c| sky[i][c] + w * colour[c]);
        }
    }
}
