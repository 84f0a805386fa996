//! The scene far away (`--far`) and scaled (`--scale`): any stage rendered there by each method,
//! the f64 tracer's truth for the same placement, and how far an image is from it; the README's
//! strip of stages 4 and 9.

use image::RgbaImage;
use raystages::placement::{MOVED_CHANNEL, extent};
use raystages::stage::SceneChoice;
use raystages::tolerance::pixel_differs;
use raystages::{Gpu, Method, Placement, RenderOptions, Result, Scene, Stage, Tracer};

use crate::probe::f32_ulp;
use crate::reference::{self, Composition};

/// The README strip's distances, in scene sizes: its columns, left to right.
pub const STRIP_FARS: [f64; 5] = [1.0, 1e3, 1e4, 1e5, 1e6];

/// A stage's scene, loaded once, traced wherever it is put.
pub struct Far {
    home: Scene,
    layers: Vec<RgbaImage>,
    depth: u32,
    composition: Composition,
    tracer: Tracer,
}

impl Far {
    /// The stage's first scene.
    pub fn new(gpu: &Gpu, stage: &Stage) -> Result<Far> {
        Far::of(gpu, stage, &stage.scenes[0])
    }

    pub fn of(gpu: &Gpu, stage: &Stage, choice: &SceneChoice) -> Result<Far> {
        let (home, layers) = choice.load(None)?;
        let tracer = Tracer::new(gpu, stage.modules, home.clone(), &layers)?;
        Ok(Far {
            home,
            layers,
            depth: choice.depth,
            composition: Composition::from_modules(stage.modules),
            tracer,
        })
    }

    fn options(&self, method: Method, size: u32) -> RenderOptions {
        RenderOptions {
            width: size,
            height: size,
            method,
            max_depth: self.depth,
            ..RenderOptions::default()
        }
    }

    /// The scene at `placement`, traced by `method` at `size` x `size` (the objects' new place
    /// is a new shader; the method's pipeline is kept beside the other's).
    pub fn render(&mut self, gpu: &Gpu, placement: Placement, method: Method, size: u32) -> Result<RgbaImage> {
        let options = self.options(method, size);
        self.tracer.set_scene(self.home.placed(placement))?;
        Ok(self.tracer.render(gpu, &options)?.image)
    }

    /// The truth there: the f64 tracer's image of the scene placed in f64 from its values at
    /// home, not from the f32 ones the GPU is given (by the robust method, whose offsets are
    /// some 5e8 times smaller in f64).
    pub fn truth(&self, placement: Placement, size: u32) -> RgbaImage {
        let options = reference::Options {
            placement,
            ..reference::Options::from(&self.options(Method::Robust, size))
        };
        reference::render::<f64>(self.composition, &self.home, &self.layers, &options).image
    }

    /// The f64 tracer's image of the very scene the robust method is given at `placement`:
    /// placed and rounded to f32, then moved about its centre. It is the robust image with exact
    /// arithmetic, so what that image differs from it by is f32's arithmetic (acne, a ray lost
    /// through an edge), not the rounding of the placement, which both share.
    pub fn truth_as_given(&self, placement: Placement, size: u32) -> RgbaImage {
        let given = self.home.placed(placement).about_centre();
        let options = reference::Options::from(&self.options(Method::Robust, size));
        reference::render::<f64>(self.composition, &given, &self.layers, &options).image
    }

    /// Whether f32 can place the scene at `placement` to within a pixel: the spacing of f32 at
    /// the placed scene's largest coordinate, camera and light included, is under the footprint
    /// of a pixel of `size` across the scene.
    pub fn resolvable(&self, placement: Placement, size: u32) -> bool {
        let placed = self.home.placed(placement);
        let largest = placed
            .spheres
            .iter()
            .map(|s| s.center)
            .chain(placed.boxes.iter().map(|b| b.world_from_box.w_axis.truncate()))
            .chain(placed.boxes.iter().flat_map(|b| [b.mins, b.maxs]))
            .chain(placed.planes.iter().map(|p| p.world_from_plane.w_axis.truncate()))
            .chain([placed.light.position, placed.camera.world_from_camera.w_axis.truncate()])
            .map(|p| f64::from(p.abs().max_element()))
            .fold(0.0, f64::max);
        f32_ulp(largest) < extent(&placed).1 / f64::from(size)
    }
}

/// How far an image is from the truth: its pixels off by more than [`MOVED_CHANNEL`] in a
/// channel, and how many of those are edges, whose colour the truth has within a pixel of them
/// (a silhouette or a reflected edge moved by a pixel at most). The rest are surfaces: a colour
/// found nowhere near, such as acne; and the error summed over the image, each pixel's largest
/// channel difference, which says which of two images is closer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OffTruth {
    pub off: usize,
    pub edges: usize,
    pub error: u64,
}

impl OffTruth {
    pub fn surfaces(self) -> usize {
        self.off - self.edges
    }

    pub fn of(truth: &RgbaImage, image: &RgbaImage) -> OffTruth {
        let near = |a: &image::Rgba<u8>, b: &image::Rgba<u8>| !pixel_differs(a, b, MOVED_CHANNEL);
        let (w, h) = truth.dimensions();
        let mut off = OffTruth {
            off: 0,
            edges: 0,
            error: 0,
        };
        for (x, y, p) in image.enumerate_pixels() {
            let t = truth.get_pixel(x, y);
            off.error +=
                p.0.iter()
                    .zip(t.0)
                    .map(|(a, b)| u64::from(a.abs_diff(b)))
                    .max()
                    .unwrap_or(0);
            if near(p, t) {
                continue;
            }
            off.off += 1;
            let xs = x.saturating_sub(1)..=(x + 1).min(w - 1);
            let neighbours = xs.flat_map(|nx| (y.saturating_sub(1)..=(y + 1).min(h - 1)).map(move |ny| (nx, ny)));
            if neighbours.into_iter().any(|(nx, ny)| near(p, truth.get_pixel(nx, ny))) {
                off.edges += 1;
            }
        }
        off
    }
}

/// The strip: a row per stage and method (each stage's lecture method above its robust one), a
/// column per distance of [`STRIP_FARS`], each tile `size` x `size`.
pub fn strip(gpu: &Gpu, stages: &[&Stage], size: u32) -> Result<RgbaImage> {
    let rows = (stages.len() * Method::ALL.len()) as u32;
    let mut out = RgbaImage::new(size * STRIP_FARS.len() as u32, size * rows);
    let mut row = 0;
    for stage in stages {
        let mut far = Far::new(gpu, stage)?;
        for method in Method::ALL {
            for (column, d) in STRIP_FARS.into_iter().enumerate() {
                let tile = far.render(gpu, Placement { far: d, scale: 1.0 }, method, size)?;
                image::imageops::replace(&mut out, &tile, i64::from(size) * column as i64, i64::from(size) * row);
            }
            row += 1;
        }
    }
    Ok(out)
}
