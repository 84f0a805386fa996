//! The CPU reference tracer (`raystages_lab::reference`): its geometry checked against closed forms
//! on seeded random rays, its renders against the GPU's, and its f32 form against its f64 form.

mod common;

use common::{RAY_STAGES, stages};
use glam::{DVec3, Vec3, vec3};
use raystages::tolerance::{Adapter, tolerance};
use raystages::{Material, RenderOptions, Scene, Stage};
use raystages_lab::compare::compare;
use raystages_lab::reference::{self, Composition, Method, Options, Reference};

/// The library's splitmix64, with the draws these tests need, so that every run draws the same rays.
struct SplitMix(raystages::rng::SplitMix64);

impl SplitMix {
    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.next_f64()
    }

    /// Uniform on the unit sphere.
    fn unit(&mut self) -> DVec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, std::f64::consts::TAU);
        let s = (1.0 - z * z).sqrt();
        DVec3::new(s * phi.cos(), s * phi.sin(), z)
    }

    fn vec3(&mut self, lo: f32, hi: f32) -> Vec3 {
        let mut f = || self.range(f64::from(lo), f64::from(hi)) as f32;
        vec3(f(), f(), f())
    }
}

/// A direction into the side of a surface that `n` points away from, at least 17 degrees
/// from grazing, so that a real second hit on a convex object is far away.
fn into(rng: &mut SplitMix, n: DVec3) -> DVec3 {
    loop {
        let d = (rng.unit() - n * 1.5).normalize();
        if d.dot(n) < -0.3 {
            return d;
        }
    }
}

/// The stage-5 shader: spheres and oriented boxes, no planes or room.
fn world() -> Composition {
    Composition::from_modules(stages::stage5::STAGE.modules)
}

fn one_sphere(center: Vec3, radius: f32) -> Scene {
    let mut s = Scene::lecture();
    let m = s.material(Material::lecture(Vec3::ONE));
    s.sphere(center, radius, m);
    s
}

/// Leaving the hit of the ray from `origin` along `dir` in `next`, from the robust origin: a hit
/// back on the same surface this close is a self-hit.
fn self_hit(scene: &Scene, origin: DVec3, dir: DVec3, next: DVec3, same: impl Fn(DVec3, i32) -> bool) -> bool {
    let (origin, dir, next) = (origin.to_array(), dir.to_array(), next.to_array());
    let start = reference::spawn::<f64>(world(), scene, origin, dir, Method::Robust, next).expect("a hit to leave");
    reference::closest_hit::<f64>(world(), scene, start, next, Method::Robust)
        .is_some_and(|(t, normal, object)| t < 1e-6 && same(normal.into(), object))
}

/// Seeded rays at random spheres, from far outside, near and inside: the robust f64 hit is on
/// the sphere, at the analytic root, with a unit normal facing the ray; leaving it with the
/// robust offset never finds the sphere again at once; and for well-conditioned rays the
/// lecture's quadratic agrees.
#[test]
fn sphere_hits_are_exact() {
    let mut rng = SplitMix(raystages::rng::SplitMix64(0x5eed_0001));
    let (mut hits, mut agreed) = (0, 0);
    for i in 0..4000 {
        let center = rng.vec3(-10.0, 10.0);
        let radius = rng.range(0.05, 5.0) as f32;
        let scene = one_sphere(center, radius);
        let (c, r) = (center.as_dvec3(), f64::from(radius));
        // Near (up to 20 radii), far (up to 1000) and inside, aimed at a point up to 1.2 radii
        // from the centre, so that some miss and some graze.
        let distance = match i % 4 {
            0 | 1 => r * rng.range(1.01, 20.0),
            2 => r * rng.range(20.0, 1000.0),
            _ => r * rng.range(0.0, 0.99),
        };
        let origin = c + rng.unit() * distance;
        let target = c + rng.unit() * (r * rng.range(0.0, 1.2));
        let dir = (target - origin).normalize();
        // The closed form, from the ray's closest approach to the centre.
        let f = origin - c;
        let t_mid = -f.dot(dir);
        let h2 = r * r - (f + dir * t_mid).length_squared();
        if h2.abs() < 1e-6 * r * r {
            continue; // grazing: hit or miss is a matter of rounding
        }
        let expected = (h2 > 0.0)
            .then(|| [t_mid - h2.sqrt(), t_mid + h2.sqrt()])
            .and_then(|roots| roots.into_iter().find(|&t| t > 0.0));
        let got = reference::closest_hit::<f64>(world(), &scene, origin.to_array(), dir.to_array(), Method::Robust);
        let (Some(t_exp), Some((t, n, object))) = (expected, got) else {
            assert_eq!(
                expected.is_some(),
                got.is_some(),
                "ray {i}: expected {expected:?}, got {got:?}"
            );
            continue;
        };
        hits += 1;
        let n = DVec3::from(n);
        assert_eq!(object, 0);
        assert!(
            (t - t_exp).abs() <= 1e-9 * t_exp.max(1.0),
            "ray {i}: t {t} against {t_exp}"
        );
        let p = origin + dir * t;
        assert!(
            ((p - c).length() - r).abs() <= 1e-9 * r,
            "ray {i}: |p - c| {} against r {r}",
            (p - c).length()
        );
        assert!((n.length() - 1.0).abs() <= 1e-12, "ray {i}: |n| = {}", n.length());
        assert!(n.dot(dir) <= 0.0, "ray {i}: the normal faces away from the ray");
        let on_sphere = |_: DVec3, object: i32| object == 0;
        assert!(
            !self_hit(&scene, origin, dir, dir.reflect(n), on_sphere),
            "ray {i}: the mirror ray hits its own sphere"
        );
        assert!(
            !self_hit(&scene, origin, dir, into(&mut rng, n), on_sphere),
            "ray {i}: the inward ray hits its own sphere"
        );
        // Well conditioned: not far, not inside, not within a tenth of a radius of grazing.
        if i % 4 < 2 && h2 > 0.01 * r * r {
            let lecture =
                reference::closest_hit::<f64>(world(), &scene, origin.to_array(), dir.to_array(), Method::Lecture);
            let (t_l, n_l, _) = lecture.unwrap_or_else(|| panic!("ray {i}: the lecture misses"));
            let n_l = DVec3::from(n_l);
            assert!(
                (t_l - t).abs() <= 1e-9 * t.max(1.0),
                "ray {i}: lecture t {t_l} against {t}"
            );
            assert!(
                (n_l - n).length() <= 1e-9,
                "ray {i}: lecture normal {n_l:?} against {n:?}"
            );
            agreed += 1;
        }
    }
    assert!(
        hits > 2000 && agreed > 800,
        "too few hits to judge: {hits} hits, {agreed} compared"
    );
}

/// Seeded rays at random oriented boxes: the robust f64 hit lies on a face of the box (in its
/// own space), the normal is that face's, unit and facing the ray; leaving it with the robust
/// offset never finds the same face again at once; and the lecture agrees on rays that are
/// parallel to no slab.
#[test]
fn box_hits_are_exact() {
    let mut rng = SplitMix(raystages::rng::SplitMix64(0x5eed_0002));
    let mut hits = 0;
    for i in 0..3000 {
        let half = rng.vec3(0.1, 3.0);
        let mut scene = Scene::lecture();
        let m = scene.material(Material::lecture(Vec3::ONE));
        scene.oriented_box(-half, half, rng.vec3(-5.0, 5.0), rng.vec3(-180.0, 180.0), m);
        let b = scene.boxes[0];
        let size = f64::from(half.max_element());
        let (world_from_box, box_from_world) = (b.world_from_box.as_dmat4(), b.box_from_world.as_dmat4());
        let h = half.as_dvec3();
        let local_point =
            |rng: &mut SplitMix, k: f64| h * DVec3::new(rng.range(-k, k), rng.range(-k, k), rng.range(-k, k));
        let inside = i % 4 == 3;
        let origin = if inside {
            world_from_box.transform_point3(local_point(&mut rng, 0.99))
        } else {
            world_from_box.w_axis.truncate() + rng.unit() * (size * rng.range(2.0, 50.0))
        };
        let target = world_from_box.transform_point3(local_point(&mut rng, 1.2));
        let dir = (target - origin).normalize();
        let Some(hit) =
            reference::closest_hit::<f64>(world(), &scene, origin.to_array(), dir.to_array(), Method::Robust)
        else {
            continue;
        };
        let (t, n, object) = (hit.0, DVec3::from(hit.1), hit.2);
        hits += 1;
        assert_eq!(object, 4);
        let q = box_from_world.transform_point3(origin + dir * t);
        let tol = 1e-9 * size.max(1.0);
        assert!(
            (0..3).all(|a| q[a].abs() <= h[a] + tol),
            "ray {i}: {q:?} is outside the box"
        );
        let face = (0..3)
            .find(|&a| (q[a].abs() - h[a]).abs() <= tol)
            .unwrap_or_else(|| panic!("ray {i}: {q:?} is on no face"));
        assert!((n.length() - 1.0).abs() <= 1e-12, "ray {i}: |n| = {}", n.length());
        assert!(n.dot(dir) <= 0.0, "ray {i}: the normal faces away from the ray");
        let face_normal = world_from_box.transform_vector3(DVec3::AXES[face]).normalize();
        assert!(
            n.dot(face_normal).abs() >= 1.0 - 1e-6,
            "ray {i}: {n:?} is not face {face}'s normal"
        );
        // A plane face can only be met again by a ray that turns back: any hit on it is a self-hit.
        let same_face = |normal: DVec3, object: i32| object == 4 && normal.dot(n).abs() > 0.999;
        assert!(
            !self_hit(&scene, origin, dir, dir.reflect(n), same_face),
            "ray {i}: the mirror ray hits its own face"
        );
        assert!(
            !self_hit(&scene, origin, dir, into(&mut rng, n), same_face),
            "ray {i}: the inward ray hits its own face"
        );
        let lecture =
            reference::closest_hit::<f64>(world(), &scene, origin.to_array(), dir.to_array(), Method::Lecture);
        assert_eq!(lecture, Some(hit), "ray {i}: the lecture's slabs differ");
    }
    assert!(hits > 1500, "too few hits to judge: {hits}");
}

/// The robust f32 offset keeps f32 rays off their own surface too (no hit back within 1e-3,
/// far below any real second hit of these rays), for origins up to 1000 radii away: the hit
/// point is put back on the sphere in the sphere's frame, and the next ray starts past its
/// error bound.
#[test]
fn robust_f32_origins_leave_the_surface() {
    let mut rng = SplitMix(raystages::rng::SplitMix64(0x5eed_0003));
    let mut hits = 0;
    for i in 0..3000 {
        let center = rng.vec3(-10.0, 10.0);
        let radius = rng.range(0.05, 5.0) as f32;
        let scene = one_sphere(center, radius);
        let (c, r) = (center.as_dvec3(), f64::from(radius));
        let origin = c + rng.unit() * (r * 10f64.powf(rng.range(0.05, 3.0)));
        let dir = (c + rng.unit() * (r * 0.95) - origin).normalize();
        let (origin, dir) = (origin.to_array(), dir.to_array());
        let Some((_, n, _)) = reference::closest_hit::<f32>(world(), &scene, origin, dir, Method::Robust) else {
            continue;
        };
        hits += 1;
        let n = DVec3::from(n);
        for (what, d) in [("mirror", DVec3::from(dir).reflect(n)), ("inward", into(&mut rng, n))] {
            let d = d.to_array();
            let o = reference::spawn::<f32>(world(), &scene, origin, dir, Method::Robust, d).expect("the same hit");
            let again = reference::closest_hit::<f32>(world(), &scene, o, d, Method::Robust);
            assert!(
                again.is_none_or(|(t, _, _)| t >= 1e-3),
                "ray {i}: the f32 {what} ray hits its own sphere at {again:?}"
            );
        }
    }
    assert!(hits > 2000, "too few hits to judge: {hits}");
}

/// A ray along a face's plane, parallel to its slab: the lecture's 0 / 0 is NaN there and the
/// ray slips through; the robust slab sees that it is inside the slab and hits the front face.
#[test]
fn robust_slabs_need_no_inf() {
    let mut scene = Scene::lecture();
    let m = scene.material(Material::lecture(Vec3::ONE));
    scene.aabb(Vec3::splat(-1.0), Vec3::splat(1.0), m);
    let aligned = Composition::from_modules(stages::stage4::STAGE.modules);
    let (origin, dir) = ([1.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
    assert_eq!(
        reference::closest_hit::<f32>(aligned, &scene, origin, dir, Method::Robust),
        Some((4.0, [0.0, 0.0, 1.0], 4))
    );
    assert_eq!(
        reference::closest_hit::<f32>(aligned, &scene, origin, dir, Method::Lecture),
        None
    );
    // Just outside the slab, parallel: a miss either way.
    let outside = [1.0 + 1e-6, 0.0, 5.0];
    assert_eq!(
        reference::closest_hit::<f32>(aligned, &scene, outside, dir, Method::Robust),
        None
    );
}

#[test]
fn features_follow_the_module_lists() {
    let stage2 = Composition::from_modules(stages::stage2::STAGE.modules);
    assert!(!stage2.phong && !stage2.oriented && !stage2.texture && !stage2.room);
    assert_eq!(stage2.walk, reference::Walk::Trace);
    let stage4 = Composition::from_modules(stages::stage4::STAGE.modules);
    assert!(stage4.phong && !stage4.unlit && stage4.shadow && !stage4.oriented);
    assert!(!Composition::from_modules(stages::stage3::STAGE.modules).shadow);
    let stage10 = Composition::from_modules(stages::stage10::STAGE.modules);
    assert!(stage10.phong && stage10.unlit && stage10.shadow && stage10.oriented && stage10.texture && stage10.room);
    assert_eq!(stage10.walk, reference::Walk::Stack);
    let walks: Vec<_> = RAY_STAGES
        .iter()
        .map(|s| Composition::from_modules(s.modules).walk)
        .collect();
    use reference::Walk::*;
    assert_eq!(
        walks,
        [Trace, Trace, Trace, Trace, Trace, Trace, Reflect, Refract, Stack]
    );
}

/// The pinhole maps pixel (w/2, h/2 - 1) straight down the camera's -z, and row 0 to the top.
#[test]
fn primary_rays_follow_the_lecture() {
    let scene = raystages::scenes::program_16_2();
    assert_eq!(
        reference::primary_ray(&scene, 64, 63, 128, 128),
        ([0.0, 0.0, 5.0], [0.0, 0.0, -1.0])
    );
    let (_, top_left) = reference::primary_ray(&scene, 0, 0, 128, 128);
    let expected = DVec3::new(-1.0, 1.0 - 2.0 / 128.0, -1.0).normalize();
    assert!(DVec3::from(top_left).distance(expected) < 1e-15, "{top_left:?}");
    // Twice as wide: x spans twice the range, pixels stay square.
    let (_, left) = reference::primary_ray(&scene, 0, 31, 128, 64);
    assert!(
        DVec3::from(left).distance(DVec3::new(-2.0, 0.0, -1.0).normalize()) < 1e-15,
        "{left:?}"
    );
}

fn reference_render<T: reference::Real>(stage: &raystages::Stage, scene: &str, size: u32, method: Method) -> Reference {
    let choice = stage.scene(scene).expect("the stage has the scene");
    let (built, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
    let options = Options::from(&RenderOptions {
        width: size,
        height: size,
        max_depth: choice.depth,
        method,
        ..RenderOptions::default()
    });
    reference::render::<T>(Composition::from_modules(stage.modules), &built, &layers, &options)
}

/// The FLIP mean allowed between the GPU's render and the f64 reference, per scene: its row of
/// the tolerance table (`raystages::tolerance`).
fn flip_bound(stage: &Stage, scene: &str) -> f32 {
    let name = raystages::check::snapshot_name(stage, scene);
    tolerance(Adapter::F64Tracer, &name)
        .unwrap_or_else(|| panic!("no FLIP bound measured for {name}"))
        .flip
}

/// Every stage's scene, and each of stage 10's, traced by the GPU and by the f64 reference, with
/// the lecture's methods (the course's images), the robust ones, and 4 antialiasing samples: the
/// images agree under FLIP and the mean rays per pixel within 1%. On lavapipe, where every
/// pixel's ray count matched, the total and the most in one pixel must match exactly.
#[test]
fn the_gpu_matches_the_f64_reference() {
    let exact = common::gpu().is_reference();
    println!(
        "{:<28} {:>8} {:>4} {:>9} {:>9}   on {}",
        "GPU vs f64 reference",
        "FLIP",
        "max",
        "GPU rays",
        "ref rays",
        common::gpu().describe()
    );
    for stage in RAY_STAGES {
        let features = Composition::from_modules(stage.modules);
        for choice in stage.scenes {
            let (scene, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
            let mut tracer = common::tracer(stage, choice.name);
            for (method, samples) in [(Method::Lecture, 1), (Method::Robust, 1), (Method::Lecture, 4)] {
                let options = RenderOptions {
                    width: 128,
                    height: 128,
                    max_depth: choice.depth,
                    method,
                    samples,
                    ..RenderOptions::default()
                };
                let gpu = tracer.render(common::gpu(), &options).unwrap_or_else(|e| panic!("{e}"));
                let cpu = reference::render::<f64>(features, &scene, &layers, &Options::from(&options));
                let d = compare(&cpu.image, &gpu.image);
                let total: u64 = cpu.hits.iter().map(|h| u64::from(h.rays)).sum();
                let rays = total as f64 / cpu.hits.len() as f64;
                let name = format!("{} {} {} x{samples}", stage.name, choice.name, method.name());
                println!(
                    "{name:<28} {:>8.5} {:>4} {:>9.4} {rays:>9.4}",
                    d.flip_mean,
                    d.max_channel,
                    gpu.rays.mean()
                );
                let bound = flip_bound(stage, choice.name);
                assert!(d.flip_mean <= bound, "{name}: FLIP mean {} above {bound}", d.flip_mean);
                assert!(
                    (rays - gpu.rays.mean()).abs() <= 0.01 * gpu.rays.mean(),
                    "{name}: {rays} rays per pixel against the GPU's {}",
                    gpu.rays.mean()
                );
                if exact {
                    // Measured equal to the level on lavapipe (see flip_bound).
                    if matches!(stage.name, "stage2" | "stage3" | "stage4" | "stage5") {
                        assert_eq!(d.max_channel, 0, "{name}: stages 2-5 match the f64 reference exactly");
                    }
                    let most = cpu.hits.iter().map(|h| h.rays).max().unwrap_or(0);
                    assert_eq!(
                        (total, most),
                        (gpu.rays.total, gpu.rays.max),
                        "{name}: rays (total, most)"
                    );
                }
            }
        }
    }
}

/// Stage 4 in f32 and in f64: the same object in every pixel, the same rays, t and the normal
/// close, and the colours at most one level apart in at most a few pixels. At 256 x 256 they
/// differed in one pixel by one level (FLIP mean 2.8e-6); t by 2.1e-5 relative and the normal by
/// 6.3e-5 at most, both at the sphere's silhouette, where the lecture's quadratic loses half its
/// digits. The bounds are about twice those: both sides run on the CPU, deterministically.
#[test]
fn f32_and_f64_agree() {
    let stage = &stages::stage4::STAGE;
    let single = reference_render::<f32>(stage, "lecture", 256, Method::Lecture);
    let double = reference_render::<f64>(stage, "lecture", 256, Method::Lecture);
    for (i, (a, b)) in single.hits.iter().zip(&double.hits).enumerate() {
        assert_eq!((a.object, a.rays), (b.object, b.rays), "pixel {i}");
        if b.object >= 0 {
            assert!((a.t - b.t).abs() <= 5e-5 * b.t, "pixel {i}: t {} against {}", a.t, b.t);
            assert!(
                DVec3::from(a.normal).distance(b.normal.into()) <= 1.5e-4,
                "pixel {i}: {:?} against {:?}",
                a.normal,
                b.normal
            );
        }
    }
    let d = compare(&double.image, &single.image);
    assert!(
        d.max_channel <= 1 && d.pixels_differing <= 2,
        "{} pixels differ, by up to {}",
        d.pixels_differing,
        d.max_channel
    );
    assert!(d.flip_mean <= 1e-5, "FLIP mean {}", d.flip_mean);
}
