//! The six faces of the sky over the sea, each texel the colour of its direction.

use image::RgbaImage;

use super::noise::{NO_WRAP, fbm};
use super::{Rgb, SIZE, mix, pixel, shade, smoothstep};

/// Where the sun stands: ahead of the lecture's camera, to the left and low.
const SUN: [f32; 3] = [-0.45, 0.3, -0.84];
const ZENITH: Rgb = [0.16, 0.38, 0.74];
const HORIZON: Rgb = [0.74, 0.84, 0.92];
const CLOUD: Rgb = [0.98, 0.97, 0.95];
const CLOUD_SHADE: Rgb = [0.62, 0.66, 0.74];
const DEEP_WATER: Rgb = [0.02, 0.10, 0.18];
const SUNLIGHT: Rgb = [1.0, 0.92, 0.72];

/// Room face `face`'s texel (x, y) as the direction from the room's centre that shows it: the
/// inverse of `room_uv` in `shaders/room.wgsl` (face 0 is the -x wall, ..., 5 the +z wall),
/// with the texel's centre at u = (x + 1/2) / SIZE and v running up the image.
pub fn face_direction(face: usize, x: u32, y: u32) -> [f32; 3] {
    let u = 2.0 * (x as f32 + 0.5) / SIZE as f32 - 1.0;
    let v = 1.0 - 2.0 * (y as f32 + 0.5) / SIZE as f32;
    match face {
        0 => [-1.0, v, u],
        1 => [1.0, v, -u],
        2 => [u, -1.0, v],
        3 => [u, 1.0, -v],
        4 => [-u, v, -1.0],
        _ => [u, v, 1.0],
    }
}

/// One face of the sky over the sea: each texel the colour of its direction, so that the six
/// meet without a seam where the room's face coordinates are right.
pub(super) fn sea_face(face: usize) -> RgbaImage {
    shade(|x, y| sea_and_sky(face_direction(face, x, y)))
}

/// The sky over the sea along `d` as its texels store it, 8 bits a channel.
pub fn sky_texel(d: [f32; 3]) -> [u8; 3] {
    let p = pixel(sea_and_sky(d)).0;
    [p[0], p[1], p[2]]
}

fn normalize(d: [f32; 3]) -> [f32; 3] {
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c / l)
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The colour seen along direction `d` (any length): above the horizon a gradient from haze to
/// blue with clouds on a plane overhead and the sun's glow; below, the sea, darker straight
/// down and bright with the sky's reflection towards the horizon, with waves and the sun's path.
/// Functions of the direction only, so continuous across the faces.
pub fn sea_and_sky(d: [f32; 3]) -> Rgb {
    let d = normalize(d);
    let sun = normalize(SUN);
    let up = d[1];
    let sky = |up: f32, x: f32, z: f32| {
        let base = mix(HORIZON, ZENITH, smoothstep(0.0, 1.0, up.max(0.0).sqrt()));
        // Clouds on a plane above: farther clouds bunch up towards the horizon.
        let h = up.max(0.0) + 0.08;
        let n = fbm(1.6 * x / h, 1.6 * z / h, (NO_WRAP, NO_WRAP), 5, 71);
        let cover = smoothstep(0.0, 0.5, n) * smoothstep(0.0, 0.2, up);
        let cloud = mix(CLOUD_SHADE, CLOUD, smoothstep(-0.2, 0.7, n));
        mix(base, cloud, 0.9 * cover)
    };
    let glow = |c: f32| {
        let g = smoothstep(0.8, 1.0, c);
        0.35 * g * g * g + 0.9 * smoothstep(0.9975, 0.999, c)
    };
    if up >= 0.0 {
        let c = sky(up, d[0], d[2]);
        return std::array::from_fn(|i| c[i] + SUNLIGHT[i] * glow(dot(d, sun)));
    }
    // The sea: waves tilt the mirrored ray a little; Schlick's Fresnel term in its plain powers.
    let down = -up;
    let h = down + 0.02;
    // Waves shrink towards the horizon, but no finer than a few texels.
    let calm = smoothstep(0.0, 0.25, down);
    let w = fbm(
        2.0 * d[0] / h.max(0.1),
        5.0 * d[2] / h.max(0.1),
        (NO_WRAP, NO_WRAP),
        2,
        83,
    ) * calm;
    let mirrored = [d[0], (down + 0.04 * w).max(0.0), d[2]];
    let k = 1.0 - mirrored[1].min(1.0);
    let fresnel = 0.02 + 0.98 * k * k * k * k * k;
    let reflected = sky(mirrored[1], d[0], d[2]);
    let water = mix(DEEP_WATER, reflected, fresnel);
    let glitter = glow(dot(normalize(mirrored), sun)) * (0.6 + 0.4 * w);
    std::array::from_fn(|i| water[i] + 0.8 * fresnel.max(0.3) * SUNLIGHT[i] * glitter)
}
