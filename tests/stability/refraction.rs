//! Refraction's hard cases in the stage's own code: rays from inside the sphere, and total
//! internal reflection in a clear cube.

use crate::common::{self, gpu, stages};
use crate::shared::run;
use glam::{Vec3, vec3};
use raystages::{Material, Method, RenderOptions, Scene, Tracer};
use raystages_lab::probe::{ProbeKind, ProbeRay};
use raystages_lab::reference::{self, Composition};

/// The FLIP mean allowed between stage 9's render of the TIR cube and the f64 reference's:
/// twice what lavapipe gave when it was set, 0.0051 with the robust methods, and 1.7 times what
/// it gives now, 0.0059 (`cargo test --test stability refraction -- --nocapture`).
const TIR_CUBE_FLIP: f32 = 0.0102;

/// Refraction's hard cases, in the stage's own `bend` and intersection code: a ray that starts
/// inside the sphere finds the far side with the normal facing it; entering and leaving use
/// reciprocal ratios; past the critical angle `refract` returns zero and `bend` mirrors instead.
#[test]
fn refraction_cases() {
    // Inside the sphere: both methods take the far root and flip the normal.
    let modules = stages::stage9::STAGE.modules;
    let mut scene = Scene::lecture();
    let glass = scene.material(
        Material::lecture(Vec3::ONE)
            .weights(0.0, 0.0, 2.0)
            .ior_ratio(raystages::scenes::GLASS_IOR_RATIO),
    );
    scene.sphere(Vec3::ZERO, 1.0, glass);
    let rays = [
        ProbeRay::new([0.2, 0.1, 0.0], [0.0, 0.0, -1.0]),
        ProbeRay::new([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
    ];
    for method in [Method::Lecture, Method::Robust] {
        for (r, h) in rays.iter().zip(run(modules, &scene, method, ProbeKind::Hit, &rays)) {
            let dir = Vec3::from_slice(&r.dir);
            let radius = (Vec3::from_slice(&r.origin) + dir * h.t).length();
            let facing = Vec3::from_slice(&h.n).dot(dir);
            println!(
                "{:8} inside: t {:.6}, |p| {radius:.6}, n.d {facing:.3}",
                method.name(),
                h.t
            );
            assert!(
                h.object >= 0 && h.t > 0.0 && (radius - 1.0).abs() < 1e-5,
                "the far side is hit"
            );
            assert!(facing < 0.0, "the normal faces the ray");
        }
    }
    // The full glass render in both methods: no NaN shows as a black or pink hole, and the
    // image is the same to within a few levels.
    let render = |method| {
        // With the pink clear, which the shipped main.wgsl skips, so that a pixel left out shows.
        let mut t = common::tuned_tracer(&stages::stage9::STAGE, "lecture", common::clearing());
        t.render(
            gpu(),
            &RenderOptions {
                width: 128,
                height: 128,
                max_depth: 3,
                method,
                ..RenderOptions::default()
            },
        )
        .expect("renders")
    };
    let (lecture, robust) = (render(Method::Lecture), render(Method::Robust));
    let d = raystages_lab::compare::compare(&lecture.image, &robust.image);
    println!(
        "stage 9, lecture against robust: FLIP {:.4}, {} pixels differ",
        d.flip_mean, d.pixels_differing
    );
    assert_eq!(common::pink_pixels(&robust.image), 0);
    assert!(d.flip_mean < 0.02, "the two methods agree on a well-conditioned scene");
    // Total internal reflection: a clear cube turned 45 degrees shows the camera an edge, so
    // rays that enter one face meet the next face past the critical angle (41.8 degrees for
    // n = 1.5) and bounce inside. With refraction only, each hit spawns one ray, so more than
    // in-and-out rays per pixel means TIR folded the refracted ray into a mirror ray; a
    // zero-direction ray would have shown as a NaN-black hole.
    let mut scene = Scene::lecture();
    let clear = scene.material(Material {
        unlit: 1,
        ..Material::lecture(Vec3::ONE)
            .weights(0.0, 0.0, 1.0)
            .ior_ratio(raystages::scenes::GLASS_IOR_RATIO)
    });
    let wall = scene.material(Material::lecture(vec3(0.25, 1.0, 1.0)));
    scene.oriented_box(
        Vec3::splat(-1.0),
        Vec3::ONE,
        vec3(0.0, 0.0, 1.0),
        vec3(0.0, 45.0, 0.0),
        clear,
    );
    scene.room(raystages::scenes::ROOM_HALF, wall);
    // Stage 9's own `bend` meets the same edge: past the critical angle it must mirror the ray,
    // as the f64 reference does, not pass it straight on or hand back a zero direction.
    let stage9 = &stages::stage9::STAGE;
    // With the pink clear, which the shipped main.wgsl skips, so that a pixel left out shows.
    let mut t9 = Tracer::with_tuning(gpu(), stage9.modules, scene.clone(), &[], common::clearing()).expect("a tracer");
    for method in [Method::Lecture, Method::Robust] {
        let options = RenderOptions {
            width: 96,
            height: 96,
            method,
            ..RenderOptions::default()
        };
        let gpu_image = t9.render(gpu(), &options).expect("renders").image;
        let cpu = reference::render::<f64>(
            Composition::from_modules(stage9.modules),
            &scene,
            &[],
            &reference::Options::from(&options),
        );
        let d = raystages_lab::compare::compare(&cpu.image, &gpu_image);
        println!(
            "{:8} stage 9 TIR cube against the f64 reference: FLIP {:.5}, {} pixels differ, max {}",
            method.name(),
            d.flip_mean,
            d.pixels_differing,
            d.max_channel
        );
        assert_eq!(common::pink_pixels(&gpu_image), 0);
        assert!(
            d.flip_mean < TIR_CUBE_FLIP,
            "stage 9's TIR differs from the reference: FLIP {}",
            d.flip_mean
        );
    }
    // With the pink clear, which the shipped main.wgsl skips, so that a pixel left out shows.
    let mut t =
        Tracer::with_tuning(gpu(), stages::stage10::STAGE.modules, scene, &[], common::clearing()).expect("a tracer");
    for method in [Method::Lecture, Method::Robust] {
        let r = t
            .render(
                gpu(),
                &RenderOptions {
                    width: 96,
                    height: 96,
                    max_depth: 12,
                    method,
                    ..RenderOptions::default()
                },
            )
            .expect("renders");
        let black = common::black_pixels(&r.image);
        println!(
            "{:8} TIR cube: {:.2} rays per pixel (max {}), {black} black pixels",
            method.name(),
            r.rays.mean(),
            r.rays.max
        );
        assert_eq!(common::pink_pixels(&r.image), 0);
        assert_eq!(black, 0, "no ray is lost to a zero direction");
        assert!(
            r.rays.max > 3 && r.rays.max <= 12,
            "TIR bounces rays inside the cube ({})",
            r.rays.max
        );
    }
}
