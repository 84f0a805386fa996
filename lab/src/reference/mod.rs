//! A CPU reference tracer: the ray stages' shaders ported to Rust, function by function.
//!
//! This file is its public face. [`real`] is the number kernel, and `port/` the port itself, one
//! file per WGSL module: each of its functions is named after, and follows, the WGSL function it
//! ports, with the same constants, the same order of operations where it matters and the same
//! edge cases: the lecture's pixel mapping, the `T_FAR` "no hit", the shadow and secondary-ray
//! offsets, the room's face numbering, the stack walk with its weights, threshold, depth and size
//! bound, and the seeded antialiasing samples.
//! Which WGSL a stage composes comes from the roles its modules declare
//! ([`Composition::from_modules`]); both of the shaders' methods are here ([`Method`], the
//! shaders' `ROBUST`). The robust hit points' error bounds are the shaders' too, in the precision
//! of `T`: in f64 they and the offsets past them are some 5e8 times smaller, except where the
//! scene's own f32 data sets the error (an oriented box's two transforms, which are each other's
//! inverse only to f32 rounding).
//!
//! It is generic over the float type ([`Real`]): in `f64` it is the oracle that the GPU's `f32`
//! renders are measured against; in `f32` it is the same arithmetic as the shaders, a CPU path
//! for speed comparisons. Rows are rendered in parallel with rayon.

mod port;
pub mod real;

use image::RgbaImage;
use rayon::prelude::*;
use raystages::scene::Scene;
use raystages::shader::{Albedo, Boxes, Closest, Module, Role, Shade, Visibility};

use self::port::{CpuTracer, Ray, camera_ray};
use self::real::M4;
pub use self::real::{Real, V3};
pub use raystages::shader::Walk;
pub use raystages::{Placement, RenderOptions};

/// Which version of the ray math to run: the GPU's own switch (`ROBUST` in the shaders), so
/// that a render's options carry over unchanged. `Lecture` is the course's formulas and fixed
/// offsets; `Robust` the RTG ch. 7 sphere roots, inf-free slabs, RTG ch. 6 origins, and
/// `|d.y| < 1e-30` for a plane's parallel test.
pub use raystages::settings::Method;

/// Which WGSL a stage composes, where the modules differ in what they compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Composition {
    /// `LIT` or `UNLIT`, which multiply by `PHONG`'s lighting, rather than `FLAT`.
    pub phong: bool,
    /// `UNLIT`: an unlit material (the sky box) is not lit.
    pub unlit: bool,
    /// `SHADOW` rather than `UNSHADOWED`.
    pub shadow: bool,
    /// `ORIENTED` rather than `ALIGNED`.
    pub oriented: bool,
    /// `TEXTURE` rather than `COLOR`.
    pub texture: bool,
    /// `WORLD_ROOM` (planes and the room too) rather than `WORLD`.
    pub room: bool,
    pub walk: Walk,
}

impl Composition {
    /// Reads what a stage's modules declare they are (their [`Role`]s).
    ///
    /// # Panics
    /// If the list fills a slot twice or leaves one of `hit_box`, `closest_hit`, `albedo`,
    /// `shade` and `raytrace` empty, or combines `flat` with a walk that calls `lighting`, or the
    /// stack with a shade other than `unlit`'s (which defines `lit`): such a shader would not
    /// compile either.
    pub fn from_modules(modules: &[Module]) -> Composition {
        let walk = required(
            "raytrace",
            filled(modules, |r| match r {
                Role::Raytrace(w) => Some(w),
                _ => None,
            }),
        );
        let shade = required(
            "shade",
            filled(modules, |r| match r {
                Role::Shade(s) => Some(s),
                _ => None,
            }),
        );
        assert!(
            shade != Shade::Flat || walk == Walk::Trace,
            "{walk:?} calls lighting, which a stage with flat.wgsl does not compose"
        );
        assert!(
            shade == Shade::Unlit || walk != Walk::Stack,
            "the stack calls lit, which only unlit.wgsl defines"
        );
        let visibility = filled(modules, |r| match r {
            Role::LightVisible(v) => Some(v),
            _ => None,
        });
        let boxes = required(
            "hit_box",
            filled(modules, |r| match r {
                Role::HitBoxes(b) => Some(b),
                _ => None,
            }),
        );
        let albedo = required(
            "albedo",
            filled(modules, |r| match r {
                Role::Albedo(a) => Some(a),
                _ => None,
            }),
        );
        let closest = required(
            "closest_hit",
            filled(modules, |r| match r {
                Role::ClosestHit(c) => Some(c),
                _ => None,
            }),
        );
        Composition {
            phong: shade != Shade::Flat,
            unlit: shade == Shade::Unlit,
            // Stages without lighting never ask whether the light is visible.
            shadow: visibility == Some(Visibility::Shadow),
            oriented: boxes == Boxes::Oriented,
            texture: albedo == Albedo::Texture,
            room: closest == Closest::WithRoom,
            walk,
        }
    }
}

/// What fills `slot`, which the shader calls.
fn required<T>(slot: &str, filled: Option<T>) -> T {
    filled.unwrap_or_else(|| panic!("the module list fills no `{slot}`"))
}

/// What the one module of `modules` that `pick` recognises declares, if one does.
///
/// # Panics
/// If two do: a slot has one implementation in a shader.
fn filled<T>(modules: &[Module], pick: impl Fn(Role) -> Option<T>) -> Option<T> {
    let mut found = modules.iter().filter_map(|m| pick(m.role).map(|v| (m.name, v)));
    let first = found.next();
    if let (Some((a, _)), Some((b, _))) = (&first, found.next()) {
        panic!("{a}.wgsl and {b}.wgsl fill the same slot");
    }
    first.map(|(_, v)| v)
}

/// What one reference render is asked for: the GPU's settings, and the stack's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The same settings as the GPU render it is compared with.
    pub render: RenderOptions,
    /// Waiting rays the stack holds: None for the GPU's (D − 1)(B − 1) (`Scene::stack_size`),
    /// or a count of one's own, to show that the GPU's bound drops no ray.
    pub stack_entries: Option<usize>,
    /// Where the scene is put, in `T` from the scene's own values (`Scene::placed` puts it in
    /// f64 and rounds it to f32 once, as the GPU is given it): in f64, the truth at `--far`.
    pub placement: Placement,
}

impl From<&RenderOptions> for Options {
    /// The same render as the GPU's with these options.
    fn from(render: &RenderOptions) -> Options {
        Options {
            render: *render,
            stack_entries: None,
            placement: Placement::HOME,
        }
    }
}

/// One pixel's primary ray (its first sample's, when antialiased), as traced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelHit {
    /// As in `ray.wgsl`: -1 for a miss, else `OBJECT_*` + the object's index.
    pub object: i32,
    /// `T_FAR` for a miss.
    pub t: f64,
    /// The unit normal, facing the ray; zero for a miss.
    pub normal: [f64; 3],
    /// Rays of the ray tree traced for the pixel, all samples, counted as `trace()` in
    /// `ray.wgsl` counts them (shadow rays are not).
    pub rays: u32,
}

/// A reference render.
pub struct Reference {
    pub image: RgbaImage,
    /// One per pixel, row by row from the top.
    pub hits: Vec<PixelHit>,
}

/// Renders `scene` as the stage with `composition` does on the GPU, rows in parallel.
///
/// # Panics
/// If the scene breaks the uniform's capacities ([`Scene::check`]), as `Tracer::new` refuses it.
pub fn render<T: Real>(composition: Composition, scene: &Scene, layers: &[RgbaImage], options: &Options) -> Reference {
    let tracer = CpuTracer::<T>::new(composition, scene, layers, options);
    let (width, height) = (options.render.width, options.render.height);
    let row = width.max(1) as usize;
    let mut pixels = vec![0u8; 4 * width as usize * height as usize];
    let mut hits = vec![
        PixelHit {
            object: -1,
            t: 0.0,
            normal: [0.0; 3],
            rays: 0
        };
        width as usize * height as usize
    ];
    pixels
        .par_chunks_mut(4 * row)
        .zip(hits.par_chunks_mut(row))
        .enumerate()
        .for_each(|(py, (out, hits))| {
            for (px, (rgba, hit)) in out.chunks_exact_mut(4).zip(hits).enumerate() {
                let (color, h) = tracer.pixel(px as u32, py as u32, width, height);
                rgba.copy_from_slice(&color);
                *hit = h;
            }
        });
    Reference {
        image: RgbaImage::from_raw(width, height, pixels).expect("width x height pixels"),
        hits,
    }
}

/// The floating-point operations of a whole render of `scene` as the stage with `composition`
/// does it, counted on the f32 port ([`real::Counted`] says what counts), pixel by pixel on this
/// thread. The bilinear filter counts as the port computes it, since on a CPU driver the
/// sampler is code too.
pub fn count_flop(composition: Composition, scene: &Scene, layers: &[RgbaImage], options: &Options) -> u64 {
    let tracer = CpuTracer::<real::Counted>::new(composition, scene, layers, options);
    let (width, height) = (options.render.width, options.render.height);
    real::take_flop();
    for py in 0..height {
        for px in 0..width {
            tracer.pixel(px, py, width, height);
        }
    }
    real::take_flop()
}

/// A tracer for single rays (not pixels), with no textures.
fn one_ray<T: Real>(composition: Composition, scene: &Scene, method: Method) -> CpuTracer<'_, T> {
    let options = Options::from(&RenderOptions {
        width: 1,
        height: 1,
        max_depth: 1,
        threshold: 0.0,
        method,
        samples: 1,
    });
    CpuTracer::<T>::new(composition, scene, &[], &options)
}

/// One ray against the scene, for probes: the closest hit (among the planes and the room too
/// if `composition.room`), as (t, normal, object id as in `ray.wgsl`).
pub fn closest_hit<T: Real>(
    composition: Composition,
    scene: &Scene,
    origin: [f64; 3],
    dir: [f64; 3],
    method: Method,
) -> Option<(f64, [f64; 3], i32)> {
    let tracer = one_ray::<T>(composition, scene, method);
    let h = tracer.closest_hit(&Ray {
        origin: V3::from_f64(origin),
        dir: V3::from_f64(dir),
    });
    (h.object >= 0).then(|| (h.t.to_f64(), h.n.to_f64(), h.object))
}

/// The primary ray through a pixel, as `camera.wgsl` makes it: (origin, unit direction).
pub fn primary_ray(scene: &Scene, px: u32, py: u32, width: u32, height: u32) -> ([f64; 3], [f64; 3]) {
    primary_ray_at(scene, px, py, width, height, (0.0, 0.0))
}

/// [`primary_ray`] through the point `offset` (in pixels, from its corner) of the pixel.
pub fn primary_ray_at(
    scene: &Scene,
    px: u32,
    py: u32,
    width: u32,
    height: u32,
    offset: (f64, f64),
) -> ([f64; 3], [f64; 3]) {
    let camera = M4::<f64>::from_mat4(scene.camera.world_from_camera);
    let r = camera_ray(&camera, px, py, width, height, offset);
    (r.origin.to_f64(), r.dir.to_f64())
}

/// Where the stage starts the next ray when one from `origin` along `dir` hits something and
/// the next leaves the hit along `leaving`: off the surface on that side, by the method's offset
/// (the robust one from the hit's error bound), computed in `T`. None for a miss.
pub fn spawn<T: Real>(
    composition: Composition,
    scene: &Scene,
    origin: [f64; 3],
    dir: [f64; 3],
    method: Method,
    leaving: [f64; 3],
) -> Option<[f64; 3]> {
    let tracer = one_ray::<T>(composition, scene, method);
    let h = tracer.closest_hit(&Ray {
        origin: V3::from_f64(origin),
        dir: V3::from_f64(dir),
    });
    let side = if h.n.dot(V3::from_f64(leaving)) < T::of(0.0) {
        -h.n
    } else {
        h.n
    };
    (h.object >= 0).then(|| tracer.offset_origin(&h, side, 0.001).to_f64())
}
