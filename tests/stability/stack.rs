//! Depth and the ray stack: facing mirrors to depth 64, and the (D - 1)(B - 1) bound, which
//! drops no ray and is reached.

use crate::common::{self, gpu, stages};
use glam::Vec3;
use image::RgbaImage;
use raystages::{Material, Method, RenderOptions, Scene, Tracer};
use raystages_lab::reference::{self, Composition};

/// Depth exhaustion: the facing mirrors of Program 16.13 at depths 1 to 64. Every hit sends one
/// ray, so the ray count stays within the depth, the energy stays bounded (the image converges
/// as the depth grows), and no pixel is NaN-black or pink. (No mirror ray survives more than 13
/// bounces here, so the depths past 14 check only that a large depth is harmless; the stack
/// itself is tested by `stack_never_drops_a_ray`.)
#[test]
fn facing_mirrors_to_depth_64() {
    // With the pink clear, which the shipped main.wgsl skips, so that a pixel left out shows.
    let mut t: Tracer = common::tuned_tracer(&stages::stage10::STAGE, "mirrors", common::clearing());
    let mut previous: Option<image::RgbaImage> = None;
    let mut last_change = u8::MAX;
    for depth in [1, 2, 3, 4, 8, 14, 16, 24, 32, 48, 63, 64] {
        for method in [Method::Lecture, Method::Robust] {
            let r = t
                .render(
                    gpu(),
                    &RenderOptions {
                        width: 48,
                        height: 48,
                        max_depth: depth,
                        method,
                        ..RenderOptions::default()
                    },
                )
                .expect("renders");
            assert_eq!(common::pink_pixels(&r.image), 0, "depth {depth}");
            assert!(
                r.rays.max <= depth,
                "depth {depth}: at most one ray per level in an all-mirror scene"
            );
            let black = common::black_pixels(&r.image);
            assert_eq!(black, 0, "depth {depth}: no black (lost) pixel");
            if method == Method::Robust {
                if let Some(prev) = &previous {
                    last_change = raystages_lab::compare::compare(prev, &r.image).max_channel;
                }
                println!(
                    "depth {depth:2}: {:.2} rays per pixel (max {}), change from the depth before {last_change}",
                    r.rays.mean(),
                    r.rays.max
                );
                previous = Some(r.image);
            }
        }
    }
    assert!(
        last_change <= 1,
        "from depth 63 to 64 the image changes by at most one level (it converges)"
    );
}

/// Stack exhaustion: stage 10 `combined` with no cut-off, where the glass sphere sends two rays
/// at every hit, at depths 1 to 12. The stack holds (D - 1)(B - 1) waiting rays. On the GPU and
/// on the CPU, with that bound, every pixel traces exactly as many rays as the CPU reference with
/// a stack 16 times deeper: the bound drops no ray. It also prints how many entries each depth
/// really needs, and asserts that more than one ray does wait.
#[test]
fn stack_never_drops_a_ray() {
    let stage = &stages::stage10::STAGE;
    let choice = stage.scene("combined").expect("stage 10 has combined");
    let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    let mut t = Tracer::new(gpu(), stage.modules, scene.clone(), &layers).expect("a tracer");
    let features = Composition::from_modules(stage.modules);
    let (mut deepest, mut fullest) = (0, 0);
    for depth in 1..=12 {
        let d = StackDepth::traced(&mut t, features, &scene, &layers, 32, depth);
        let bounded = d.reference_rays(None);
        let unbounded = d.reference_rays(Some(16 * d.entries.max(1)));
        assert_eq!(
            bounded, unbounded,
            "depth {depth}: the CPU's bounded stack dropped a ray"
        );
        assert_eq!(d.gpu_rays, unbounded, "depth {depth}: the GPU's stack dropped a ray");
        // The fewest entries that drop nothing: how full the stack actually gets.
        let needed = (0..=d.entries)
            .find(|&k| d.reference_rays(Some(k)) == unbounded)
            .expect("the bound itself drops nothing");
        let max = d.gpu_rays.iter().copied().max().unwrap_or(0);
        println!(
            "depth {depth:2}: stack of {:2}, {needed} used at most, at most {max:3} rays in a pixel",
            d.entries
        );
        deepest = deepest.max(max);
        fullest = fullest.max(needed);
    }
    assert!(
        deepest > 13,
        "the tree grows past what a single chain of mirrors reaches ({deepest})"
    );
    assert!(fullest >= 2, "some pixel keeps more than one ray waiting ({fullest})");
}

/// The (D - 1)(B - 1) bound is reached, so it is the smallest that drops nothing: from the
/// centre of a glass sphere every ray meets the glass square on (so never past the critical
/// angle), and every hit sends a mirror ray, traced next, and a refracted one, which waits. At
/// depth D a pixel keeps D - 1 rays waiting at once. On the GPU and the CPU the bound traces every
/// ray a much deeper stack does, and one entry fewer drops one.
#[test]
fn the_stack_bound_is_reached() {
    let stage = &stages::stage10::STAGE;
    let mut scene = Scene::lecture();
    scene.camera.world_from_camera = glam::Mat4::IDENTITY;
    let glass = scene.material(
        Material::lecture(Vec3::ONE)
            .weights(0.0, 0.5, 0.5)
            .ior_ratio(raystages::scenes::GLASS_IOR_RATIO),
    );
    scene.sphere(Vec3::ZERO, 2.0, glass);
    let mut t = Tracer::new(gpu(), stage.modules, scene.clone(), &[]).expect("a tracer");
    let features = Composition::from_modules(stage.modules);
    for depth in 2..=8 {
        let d = StackDepth::traced(&mut t, features, &scene, &[], 16, depth);
        let entries = d.entries;
        assert_eq!(entries, depth as usize - 1, "(D - 1)(B - 1) with B = 2");
        let unbounded = d.reference_rays(Some(16 * entries));
        println!(
            "depth {depth}: a stack of {entries}, {} rays in a pixel",
            unbounded.iter().max().unwrap_or(&0)
        );
        assert_eq!(
            d.reference_rays(Some(entries)),
            unbounded,
            "depth {depth}: the CPU's bound dropped a ray"
        );
        assert_eq!(d.gpu_rays, unbounded, "depth {depth}: the GPU's stack dropped a ray");
        assert_ne!(
            d.reference_rays(Some(entries - 1)),
            unbounded,
            "depth {depth}: a smaller stack would do"
        );
        // Every ray of the chain and each one that waits: 2 (D - 1) + 1 in every pixel.
        assert!(
            unbounded.iter().all(|&n| n == 2 * depth - 1),
            "depth {depth}: {unbounded:?}"
        );
    }
}

/// One depth of a stack study with no cut-off, traced once on the GPU: the stack's
/// (D - 1)(B - 1) entries and the rays in each pixel, beside which the reference is run.
struct StackDepth<'a> {
    entries: usize,
    gpu_rays: Vec<u32>,
    features: Composition,
    scene: &'a Scene,
    layers: &'a [RgbaImage],
    options: RenderOptions,
}

impl<'a> StackDepth<'a> {
    fn traced(
        t: &mut Tracer,
        features: Composition,
        scene: &'a Scene,
        layers: &'a [RgbaImage],
        size: u32,
        depth: u32,
    ) -> StackDepth<'a> {
        let options = RenderOptions {
            width: size,
            height: size,
            max_depth: depth,
            threshold: 0.0,
            ..RenderOptions::default()
        };
        let entries = raystages::generated::stack_size(t.features(), t.scene(), options.max_depth) as usize;
        let gpu_rays = t
            .render(gpu(), &options)
            .and_then(|_| t.read_ray_counts(gpu()))
            .expect("renders");
        StackDepth {
            entries,
            gpu_rays,
            features,
            scene,
            layers,
            options,
        }
    }

    /// The rays the f64 reference traces in each pixel with `stack_entries` (None: the bound).
    fn reference_rays(&self, stack_entries: Option<usize>) -> Vec<u32> {
        let o = reference::Options {
            stack_entries,
            ..reference::Options::from(&self.options)
        };
        reference::render::<f64>(self.features, self.scene, self.layers, &o)
            .hits
            .iter()
            .map(|h| h.rays)
            .collect()
    }
}
