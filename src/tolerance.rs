//! How far a render may be from its snapshot, per adapter: one table that the check (the
//! binaries, the window, the page) and the tests (snapshots, the f64 reference, the browser)
//! all read. Exact on lavapipe, where the snapshots were made; `docs/accuracy.md` has the runs
//! behind the other rows, each about twice what was measured.

use image::RgbaImage;

use crate::gpu::Gpu;

/// Where a render is compared with the snapshots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Adapter {
    /// The adapter the snapshots were made on: held exactly.
    Reference,
    /// OpenGL on llvmpipe, wgpu's fallback without a Vulkan driver.
    LlvmpipeGl,
    /// Headless Chromium's WebGPU, on SwiftShader with Tint compiling the WGSL.
    SwiftShader,
    /// The f64 tracer in `lab/`, against lavapipe's render at 128 x 128: FLIP only.
    F64Tracer,
    /// Any other adapter (a learner's GPU), not measured yet.
    Other,
}

impl Adapter {
    /// The adapter `gpu` is, for the table.
    pub fn of(gpu: &Gpu) -> Adapter {
        let info = gpu.info();
        if gpu.is_reference() {
            Adapter::Reference
        } else if info.backend == wgpu::Backend::Gl && info.name.contains("llvmpipe") {
            Adapter::LlvmpipeGl
        } else {
            Adapter::Other
        }
    }

    /// How the check's line names it.
    pub fn name(self) -> &'static str {
        match self {
            Adapter::Reference => "lavapipe",
            Adapter::LlvmpipeGl => "llvmpipe's OpenGL",
            Adapter::SwiftShader => "SwiftShader's WebGPU",
            Adapter::F64Tracer => "the f64 tracer",
            Adapter::Other => "an adapter the course has not measured (a first guess)",
        }
    }
}

/// How far a render may be from its snapshot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// The FLIP mean, which only the tests compute.
    pub flip: f32,
    /// The pixels with a channel more than [`FAR_OFF`] off.
    pub pixels: usize,
    /// The largest channel difference.
    pub channel: u8,
    /// The adapter it was measured on, for the line that says so.
    pub measured_on: &'static str,
}

/// A channel more than this far off (10% of full scale) counts a pixel as differing, under a
/// tolerance.
pub const FAR_OFF: u8 = 25;

/// One snapshot's row: (FLIP, pixels, channel) on llvmpipe's GL and on SwiftShader, and the
/// FLIP mean against the f64 tracer. Stages 2-5 are identical off lavapipe. Where a scene has
/// the checkerboard floor, a few dozen pixels on the squares' edges take the neighbour's colour,
/// since a last-bit difference in the hit point crosses the edge. SwiftShader's bilinear filter
/// weighs texels with less precision, so textured surfaces differ by a few steps there.
type Row = (&'static str, (f32, usize, u8), Option<(f32, usize, u8)>, Option<f32>);

const TABLE: &[Row] = &[
    ("stage2", (0.0, 0, 0), Some((0.0, 0, 0)), Some(0.002)),
    ("stage3", (0.0, 0, 0), Some((0.0, 0, 0)), Some(0.002)),
    ("stage4", (0.0, 0, 0), Some((0.0, 0, 0)), Some(0.002)),
    ("stage4-robust", (0.0, 0, 0), Some((0.0, 0, 0)), None),
    ("stage5", (0.0, 0, 0), Some((0.0, 0, 0)), Some(0.002)),
    ("stage6", (0.0001, 0, 2), Some((0.0015, 0, 10)), Some(0.002)),
    ("stage7", (0.0011, 90, 255), Some((0.0098, 90, 255)), Some(0.0125)),
    ("stage8", (0.0011, 80, 255), Some((0.0086, 80, 255)), Some(0.0095)),
    ("stage9", (0.0010, 70, 255), Some((0.0099, 70, 255)), Some(0.0115)),
    ("stage10", (0.0007, 50, 255), Some((0.0028, 50, 255)), Some(0.0065)),
    ("stage10-robust", (0.0007, 50, 255), None, None),
    ("stage10-mirrors", (0.0001, 0, 2), Some((0.000005, 0, 2)), Some(0.002)),
    (
        "stage10-spheres",
        (0.0007, 62, 255),
        Some((0.0092, 62, 255)),
        Some(0.0175),
    ),
    ("stage10-cubes", (0.0001, 0, 2), Some((0.0035, 0, 2)), Some(0.0067)),
];

/// Any other adapter: 1% of the lecture's 512 x 512 pixels, and the FLIP mean that wgpu's own
/// examples allow at most.
const OTHER: (f32, usize, u8) = (0.02, 2621, u8::MAX);

/// How far `adapter`'s render of `snapshot` may be from it: None where it must be exact, or
/// where the table has no row for it on that adapter (the tests say so; the check then holds
/// an unmeasured adapter to [`Adapter::Other`]'s rule).
pub fn tolerance(adapter: Adapter, snapshot: &str) -> Option<Tolerance> {
    let row = TABLE.iter().find(|row| row.0 == snapshot);
    let (flip, pixels, channel) = match adapter {
        Adapter::Reference => return None,
        Adapter::LlvmpipeGl => row?.1,
        Adapter::SwiftShader => row?.2?,
        Adapter::F64Tracer => (row?.3?, usize::MAX, u8::MAX),
        Adapter::Other => OTHER,
    };
    Some(Tolerance {
        flip,
        pixels,
        channel,
        measured_on: adapter.name(),
    })
}

/// The check `gpu` gets for `snapshot`: exact (None) on the reference adapter, else its row, or
/// the rule for an adapter not measured.
pub fn for_gpu(gpu: &Gpu, snapshot: &str) -> Option<Tolerance> {
    match Adapter::of(gpu) {
        Adapter::Reference => None,
        adapter => tolerance(adapter, snapshot).or_else(|| tolerance(Adapter::Other, snapshot)),
    }
}

/// How far off a channel may be before its pixel counts as differing: not at all when exact,
/// else [`FAR_OFF`] or the tolerance's largest difference, whichever is less.
pub fn channel_limit(tolerance: Option<Tolerance>) -> u8 {
    tolerance.map_or(0, |t| FAR_OFF.min(t.channel))
}

/// Whether two pixels differ by more than `limit` in some channel.
pub fn pixel_differs(a: &image::Rgba<u8>, b: &image::Rgba<u8>, limit: u8) -> bool {
    a.0.iter().zip(b.0).any(|(&x, y)| x.abs_diff(y) > limit)
}

/// How many pixels of `actual` differ from `expected` by more than `limit` in some channel.
pub fn count_differing(expected: &RgbaImage, actual: &RgbaImage, limit: u8) -> usize {
    expected
        .pixels()
        .zip(actual.pixels())
        .filter(|(a, b)| pixel_differs(a, b, limit))
        .count()
}

/// The largest channel difference between the two images.
pub fn largest_difference(expected: &RgbaImage, actual: &RgbaImage) -> u8 {
    expected
        .pixels()
        .zip(actual.pixels())
        .flat_map(|(a, b)| a.0.into_iter().zip(b.0).map(|(x, y)| x.abs_diff(y)))
        .max()
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_snapshot_has_a_row_on_gl() {
        for entry in std::fs::read_dir(crate::paths::snapshots()).expect("snapshots/") {
            let name = entry.expect("an entry").file_name().to_string_lossy().into_owned();
            if let Some(snapshot) = name.strip_suffix(".snap.png") {
                assert!(
                    tolerance(Adapter::LlvmpipeGl, snapshot).is_some(),
                    "no row for {snapshot}"
                );
            }
        }
    }

    #[test]
    fn counting_is_past_the_limit_not_at_it() {
        let a = RgbaImage::from_pixel(2, 1, image::Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(0, 0, image::Rgba([100, 103, 100, 255]));
        assert_eq!(count_differing(&a, &b, 3), 0);
        assert_eq!(count_differing(&a, &b, 2), 1);
    }
}
