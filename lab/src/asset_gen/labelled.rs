//! The six labelled sky-box faces (`--sky labelled`), which show any flip or rotation.

use image::RgbaImage;

use super::noise::tiled;
use super::{Rgb, SIZE, mix, pixel, shade, smoothstep, uv};

pub(super) struct Face {
    label: &'static str,
    /// Gradient top and bottom colours, then the accent blended in where the
    /// face's noise is high (clouds, soil, plaster).
    colours: [Rgb; 3],
    amount: f32,
}

/// The labelled faces (`--sky labelled`), in the layer order of the room's faces
/// ([`raystages::sky::LABELLED_FACES`]).
pub(super) const LABELLED_FACES: [Face; 6] = [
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
pub(super) fn labelled_face(face: &Face, seed: u64) -> RgbaImage {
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
