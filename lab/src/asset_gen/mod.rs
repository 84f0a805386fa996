//! Procedural texture assets for the course: an equirectangular earth map,
//! brick and ice surfaces, a star field, the six faces of a sky over the sea,
//! and six labelled sky-box faces.
//!
//! Nothing can be downloaded where the course runs, so every image is made
//! here from fixed seeds with integer hashing and plain IEEE float arithmetic
//! (no trigonometry, no `rand`): the bytes are the same on every call and on
//! every machine.

mod labelled;
mod noise;
mod sea;
mod surfaces;

use image::{Rgba, RgbaImage};

use self::labelled::{LABELLED_FACES, labelled_face};
use self::sea::sea_face;
use self::surfaces::{brick, earth, ice, stars};

pub use self::sea::{face_direction, sea_and_sky, sky_texel};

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

// The colour helpers every image uses.

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

fn mix(a: Rgb, b: Rgb, t: f32) -> Rgb {
    std::array::from_fn(|i| lerp(a[i], b[i], t))
}

fn scale(c: Rgb, k: f32) -> Rgb {
    c.map(|x| x * k)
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
