//! Comparing two renders: NVIDIA's FLIP (what a viewer would notice, 0 = identical, 1 = as
//! different as can be) and the largest channel difference.

use image::RgbaImage;

/// How far `test` is from `reference`.
#[derive(Clone, Debug)]
pub struct Difference {
    /// The mean FLIP error over all pixels.
    pub flip_mean: f32,
    /// The largest difference in any channel of any pixel, 0-255.
    pub max_channel: u8,
    /// Pixels that differ at all.
    pub pixels_differing: usize,
    /// FLIP's error map, coloured with its magma scale.
    pub error_map: RgbaImage,
}

/// Compares two images of the same size.
pub fn compare(reference: &RgbaImage, test: &RgbaImage) -> Difference {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "compared images must have the same size"
    );
    let (w, h) = reference.dimensions();
    let rgb = |img: &RgbaImage| img.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect::<Vec<u8>>();
    let errors = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference)),
        nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let flip_mean = nv_flip::FlipPool::from_image(&errors).mean();
    let colored = errors.apply_color_lut(&nv_flip::magma_lut()).to_vec();
    let error_map = RgbaImage::from_fn(w, h, |x, y| {
        let i = 3 * (y * w + x) as usize;
        image::Rgba([colored[i], colored[i + 1], colored[i + 2], 255])
    });
    Difference {
        flip_mean,
        max_channel: raystages::tolerance::largest_difference(reference, test),
        pixels_differing: raystages::tolerance::count_differing(reference, test, 0),
        error_map,
    }
}
