//! The scene far away (`--far`), as the README's strip and the tests show it: stage 4 rendered
//! at distances from home, by each method.

use image::RgbaImage;
use raystages::{Gpu, Method, Placement, RenderOptions, Result, Scene, Stage, Tracer};

/// The README strip's distances, in scene sizes: its columns, left to right.
pub const STRIP_FARS: [f64; 5] = [1.0, 1e3, 1e4, 1e5, 1e6];

/// A stage's first scene, loaded once, traced wherever it is put.
pub struct Far {
    home: Scene,
    tracer: Tracer,
}

impl Far {
    pub fn new(gpu: &Gpu, stage: &Stage) -> Result<Far> {
        let (home, layers) = stage.scenes[0].load(None)?;
        let tracer = Tracer::new(gpu, stage.modules, home.clone(), &layers)?;
        Ok(Far { home, tracer })
    }

    /// The scene at `placement`, traced by `method` at `size` x `size` (the objects' new place
    /// is a new shader; the method's pipeline is kept beside the other's).
    pub fn render(&mut self, gpu: &Gpu, placement: Placement, method: Method, size: u32) -> Result<RgbaImage> {
        let options = RenderOptions {
            width: size,
            height: size,
            method,
            ..RenderOptions::default()
        };
        self.tracer.set_scene(self.home.placed(placement))?;
        Ok(self.tracer.render(gpu, &options)?.image)
    }
}

/// The strip: a row per method (the lecture's above the robust), a column per distance of
/// [`STRIP_FARS`], each tile `size` x `size`.
pub fn strip(gpu: &Gpu, stage: &Stage, size: u32) -> Result<RgbaImage> {
    let mut far = Far::new(gpu, stage)?;
    let mut out = RgbaImage::new(size * STRIP_FARS.len() as u32, size * Method::ALL.len() as u32);
    for (row, method) in Method::ALL.into_iter().enumerate() {
        for (column, d) in STRIP_FARS.into_iter().enumerate() {
            let tile = far.render(gpu, Placement { far: d, scale: 1.0 }, method, size)?;
            image::imageops::replace(
                &mut out,
                &tile,
                i64::from(size) * column as i64,
                i64::from(size) * row as i64,
            );
        }
    }
    Ok(out)
}
