//! Procedural texture assets for the course: an equirectangular earth map,
//! brick and ice surfaces, a star field, the six faces of a sky over the sea,
//! and six labelled sky-box faces.
//!
//! Nothing can be downloaded where the course runs, so every image is made
//! here from fixed seeds with integer hashing and plain IEEE float arithmetic
//! (no trigonometry, no `rand`): the bytes are the same on every call and on
//! every machine.

use image::{Rgba, RgbaImage};

/// Width and height of every asset, in pixels.
pub const SIZE: u32 = raystages::assets::LAYER_SIZE;

type Rgb = [f32; 3];

/// Every asset, in a fixed order, as (file name, image). Deterministic: same
/// bytes every call, on every machine.
pub fn generate() -> Vec<(&'static str, RgbaImage)> {
    let mut assets = vec![
        ("earth.png", earth()),
        ("brick.png", brick()),
        ("ice.png", ice()),
        ("stars.png", stars()),
    ];
    for (face, file) in raystages::sky::SKY_FACES.iter().enumerate() {
        assets.push((*file, sea_face(face)));
    }
    for ((face, file), seed) in LABELLED_FACES.iter().zip(raystages::sky::LABELLED_FACES).zip(50..) {
        assets.push((file, labelled_face(face, seed)));
    }
    assets
}

// ---------------------------------------------------------------- randomness

use raystages::rng::{SplitMix64, mix64};

/// Hash of a lattice point under a seed.
fn hash2(x: i32, y: i32, seed: u64) -> u64 {
    mix64(mix64(seed ^ u64::from(x as u32)) ^ u64::from(y as u32))
}

/// The top 24 bits of a hash as a float in [0, 1); exact in f32.
fn unit(h: u64) -> f32 {
    (h >> 40) as f32 / (1u64 << 24) as f32
}

/// The seeded generator, for scattering stars.
struct Rng(SplitMix64);

impl Rng {
    fn next_f32(&mut self) -> f32 {
        unit(self.0.next_u64())
    }
}

// --------------------------------------------------------------------- noise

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
const NO_WRAP: i32 = 1 << 20;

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
fn fbm(x: f32, y: f32, period: (i32, i32), octaves: u32, seed: u64) -> f32 {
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
fn tiled(u: f32, v: f32, freq: i32, octaves: u32, seed: u64) -> f32 {
    let f = freq as f32;
    fbm(u * f, v * f, (freq, freq), octaves, seed)
}

// ------------------------------------------------------------------- helpers

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

fn mix(a: Rgb, b: Rgb, t: f32) -> Rgb {
    std::array::from_fn(|i| lerp(a[i], b[i], t))
}

fn scale(c: Rgb, k: f32) -> Rgb {
    c.map(|x| x * k)
}

/// Quintic fade: zero first and second derivative at lattice points.
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn pixel(c: Rgb) -> Rgba<u8> {
    let [r, g, b] = c.map(|x| (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8);
    Rgba([r, g, b, 255])
}

/// Pixel (x, y) as texture coordinates in [0, 1); x = SIZE maps back to 0.
fn uv(x: u32, y: u32) -> (f32, f32) {
    (x as f32 / SIZE as f32, y as f32 / SIZE as f32)
}

/// An image whose every pixel is `f(x, y)`.
fn shade(f: impl Fn(u32, u32) -> Rgb) -> RgbaImage {
    RgbaImage::from_fn(SIZE, SIZE, |x, y| pixel(f(x, y)))
}

// -------------------------------------------------------------------- earth

/// Equirectangular planet: x is longitude (noise wraps in x only), row 0 the north pole.
fn earth() -> RgbaImage {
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
fn brick() -> RgbaImage {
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
fn ice() -> RgbaImage {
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
fn stars() -> RgbaImage {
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

// --------------------------------------------------------- sky over the sea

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
fn sea_face(face: usize) -> RgbaImage {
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

// ------------------------------------------------------- labelled sky faces

struct Face {
    label: &'static str,
    /// Gradient top and bottom colours, then the accent blended in where the
    /// face's noise is high (clouds, soil, plaster).
    colours: [Rgb; 3],
    amount: f32,
}

/// The labelled faces (`--sky labelled`), in the layer order of the room's faces
/// ([`raystages::sky::LABELLED_FACES`]).
const LABELLED_FACES: [Face; 6] = [
    Face {
        label: "-X LEFT",
        colours: [[0.12, 0.42, 0.62], [0.62, 0.88, 0.88], [0.95, 0.98, 1.0]],
        amount: 0.45,
    },
    Face {
        label: "+X RIGHT",
        colours: [[0.30, 0.34, 0.70], [0.98, 0.66, 0.42], [1.0, 0.86, 0.75]],
        amount: 0.45,
    },
    Face {
        label: "-Y FLOOR",
        colours: [[0.20, 0.42, 0.12], [0.34, 0.56, 0.18], [0.42, 0.32, 0.16]],
        amount: 0.7,
    },
    Face {
        label: "+Y CEILING",
        colours: [[0.93, 0.91, 0.83], [0.84, 0.86, 0.90], [1.0, 1.0, 0.97]],
        amount: 0.4,
    },
    Face {
        label: "-Z FRONT",
        colours: [[0.10, 0.30, 0.80], [0.58, 0.76, 0.98], [1.0, 1.0, 1.0]],
        amount: 0.55,
    },
    Face {
        label: "+Z BACK",
        colours: [[0.26, 0.16, 0.46], [0.78, 0.55, 0.74], [0.95, 0.85, 0.95]],
        amount: 0.4,
    },
];

const INK: Rgb = [0.04, 0.04, 0.07];
const PAPER: Rgb = [0.99, 0.99, 0.97];

/// One labelled face: gradient and noise, a border, a corner marker and the label.
fn labelled_face(face: &Face, seed: u64) -> RgbaImage {
    let mut img = shade(|x, y| {
        let (u, v) = uv(x, y);
        let n = tiled(u, v, 4, 5, seed);
        let [top, bottom, accent] = face.colours;
        let cover = face.amount * smoothstep(0.0, 0.5, n);
        mix(mix(top, bottom, v), accent, cover)
    });
    const BORDER: u32 = 4;
    fill_rect(&mut img, 0, 0, SIZE, BORDER, INK);
    fill_rect(&mut img, 0, SIZE - BORDER, SIZE, BORDER, INK);
    fill_rect(&mut img, 0, 0, BORDER, SIZE, INK);
    fill_rect(&mut img, SIZE - BORDER, 0, BORDER, SIZE, INK);
    // A right triangle in the top-left corner shows any flip or rotation of the face.
    fill_triangle(&mut img, 12, 84, INK);
    fill_triangle(&mut img, 16, 72, [1.0, 0.82, 0.10]);
    draw_label(&mut img, face.label, 8);
    img
}

/// Fills the right triangle with its right angle at (at, at) and legs `leg` long.
fn fill_triangle(img: &mut RgbaImage, at: u32, leg: u32, colour: Rgb) {
    for y in 0..leg {
        fill_rect(img, at, at + y, leg - y, 1, colour);
    }
}

fn fill_rect(img: &mut RgbaImage, x: u32, y: u32, w: u32, h: u32, colour: Rgb) {
    for py in y..(y + h).min(SIZE) {
        for px in x..(x + w).min(SIZE) {
            img.put_pixel(px, py, pixel(colour));
        }
    }
}

/// Draws `text` centred, each font cell `cell` pixels square, light on a dark outline.
fn draw_label(img: &mut RgbaImage, text: &str, cell: u32) {
    let chars = text.chars().count() as u32;
    let x0 = (SIZE - (chars * 6 - 1) * cell) / 2;
    let y0 = (SIZE - 7 * cell) / 2;
    // Cells grow a little so diagonal strokes join; outlines go first so
    // every letter's fill lands on top of all of them.
    for (grow, colour) in [(cell * 5 / 8, INK), (cell / 4, PAPER)] {
        for (i, c) in text.chars().enumerate() {
            for (row, bits) in glyph(c).into_iter().enumerate() {
                for col in (0..5).filter(|col| bits & (0b10000 >> col) != 0) {
                    let x = x0 + (i as u32 * 6 + col) * cell - grow;
                    let y = y0 + row as u32 * cell - grow;
                    fill_rect(img, x, y, cell + 2 * grow, cell + 2 * grow, colour);
                }
            }
        }
    }
}

/// A 5×7 bitmap font for just the characters the labels use; bit 4 is the left column.
fn glyph(c: char) -> [u8; 7] {
    match c {
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'N' => [0x11, 0x19, 0x15, 0x13, 0x11, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '+' => [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        _ => [0; 7],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generation_is_deterministic() {
        let (a, b) = (generate(), generate());
        assert_eq!(a.len(), b.len());
        for ((name_a, img_a), (name_b, img_b)) in a.iter().zip(&b) {
            assert_eq!(name_a, name_b);
            assert!(img_a == img_b, "{name_a} differs between calls");
        }
    }

    #[test]
    fn images_are_opaque_and_sky_faces_differ() {
        let assets = generate();
        assert_eq!(assets.len(), 16);
        for (name, img) in &assets {
            assert_eq!(img.dimensions(), (SIZE, SIZE), "{name}");
            assert!(img.pixels().all(|p| p[3] == 255), "{name} is not opaque");
        }
        let means: Vec<[f64; 3]> = assets[10..]
            .iter()
            .map(|(_, img)| {
                let sum = img
                    .pixels()
                    .fold([0.0; 3], |s, p| std::array::from_fn(|c| s[c] + f64::from(p[c])));
                sum.map(|s| s / f64::from(SIZE * SIZE))
            })
            .collect();
        for (i, a) in means.iter().enumerate() {
            for b in &means[i + 1..] {
                let distance: f64 = (0..3).map(|c| (a[c] - b[c]).abs()).sum();
                assert!(distance > 10.0, "two sky faces look alike: {a:?} vs {b:?}");
            }
        }
    }
}
