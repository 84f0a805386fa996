//! Where f32 decides a single hit: the adapter's float behaviour, zero direction components,
//! grazing rays, hit points put back on the sphere, and the f32 reference's own arithmetic.

use crate::common::{gpu, stages};
use crate::shared::{dvec3, finite, run, unit};
use glam::{DVec3, Vec3, vec3};
use raystages::{Material, Method, Scene};
use raystages_lab::probe::{ProbeHit, ProbeKind, ProbeRay, float_behaviour};
use raystages_lab::reference::{self, Composition};

/// The adapter's float behaviour, printed; what the robust methods rely on is asserted.
#[test]
fn float_behaviour_of_the_adapter() {
    let f = float_behaviour(gpu()).expect("the probe runs");
    println!("{} : {f:#?}", gpu().describe());
    assert!(
        f.ulp_steps,
        "the robust ray offsets step one float outward, and their floor of 1e-30 is kept"
    );
    assert!(f.tiny_compares, "the robust slab test compares |d| with 1e-30");
    if gpu().is_reference() {
        // Measured on lavapipe; the lecture's slabs need 1/0 = inf, and the robust
        // methods never produce inf or NaN at all.
        assert!(f.one_over_zero_is_inf && !f.nan_ne_nan && f.nan_bit_test && f.inf_minus_inf_is_zero);
    }
}

/// Rays with zero direction components and origins exactly on a box's planes, edges and
/// corners. The box is closed, so a ray that runs along a face is in it (the reference agrees).
/// The lecture divides 0 by 0 there; with fast math the NaN drops out of min/max and the ray
/// misses. The lecture's own centre column has rd.x = 0 exactly and stays right: 1/0 is inf.
#[test]
fn rays_along_box_planes() {
    let modules = stages::stage4::STAGE.modules;
    let mut scene = Scene::lecture();
    let m = scene.material(Material::lecture(Vec3::ONE));
    scene.aabb(Vec3::splat(-1.0), Vec3::ONE, m);
    let features = Composition::from_modules(modules);
    let down = [0.0, 0.0, -1.0];
    let cases: [(&str, [f32; 3], [f32; 3]); 7] = [
        ("centre, rd.x = rd.y = 0", [0.0, 0.0, 5.0], down),
        ("along the +x face", [1.0, 0.3, 5.0], down),
        ("along the -y face", [0.2, -1.0, 5.0], down),
        ("along an edge", [1.0, 1.0, 5.0], down),
        ("along a corner's edge", [-1.0, -1.0, 5.0], down),
        ("from a face, inwards", [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
        ("outside, parallel", [1.5, 0.0, 5.0], down),
    ];
    let rays: Vec<ProbeRay> = cases.iter().map(|(_, o, d)| ProbeRay::new(*o, *d)).collect();
    let lecture = run(modules, &scene, Method::Lecture, ProbeKind::Hit, &rays);
    let robust = run(modules, &scene, Method::Robust, ProbeKind::Hit, &rays);
    let (mut lecture_wrong, mut robust_wrong) = (0, 0);
    for (i, (what, o, d)) in cases.iter().enumerate() {
        let truth = reference::closest_hit::<f64>(
            features,
            &scene,
            o.map(f64::from),
            d.map(f64::from),
            reference::Method::Robust,
        );
        let right = |h: &ProbeHit| match truth {
            Some((t, _, _)) => h.object >= 0 && (f64::from(h.t) - t).abs() < 1e-6,
            None => h.object < 0,
        };
        println!(
            "{what:24} truth {:>6}  lecture {:>6}  robust {:>6}",
            truth.map_or("miss".into(), |h| format!("t={}", h.0)),
            if lecture[i].object >= 0 {
                format!("t={}", lecture[i].t)
            } else {
                "miss".into()
            },
            if robust[i].object >= 0 {
                format!("t={}", robust[i].t)
            } else {
                "miss".into()
            },
        );
        lecture_wrong += usize::from(!right(&lecture[i]));
        robust_wrong += usize::from(!right(&robust[i]));
        assert!(finite(&robust[i]), "{what}: robust gave a NaN or inf");
    }
    assert!(
        right_first(&lecture),
        "the centre ray (rd.x = rd.y = 0) hits with the lecture's slabs too"
    );
    assert!(
        lecture_wrong >= 3,
        "the lecture's slabs miss rays that run along faces and edges ({lecture_wrong} wrong)"
    );
    assert_eq!(robust_wrong, 0, "the robust slabs get every case right");

    fn right_first(hits: &[ProbeHit]) -> bool {
        hits[0].object >= 0 && (hits[0].t - 4.0).abs() < 1e-6
    }
}

/// Grazing rays at a sphere's silhouette and along a rotated box's edges, in three layouts
/// (stage 5's scene as the lecture has it, moved off the axes by 100 times its size, and by
/// 1e5 times): no NaN anywhere, no holes at the silhouette (a miss where the exact answer is a
/// clear hit), and at the edges the same misses with either method.
#[test]
fn grazing_rays() {
    // Rays aimed exactly at the box's edges that f64 hits and f32 misses, on lavapipe, with
    // either method, in each layout.
    const LAYOUTS: [(&str, Vec3, usize); 3] = [
        ("as is", Vec3::ZERO, 296),
        ("moved", vec3(370.0, -130.0, 210.0), 185),
        ("far", vec3(370.0e3, -130.0e3, 210.0e3), 0),
    ];
    for (layout, shift, edge_holes) in LAYOUTS {
        grazing_in(layout, shift, edge_holes);
    }
}

fn grazing_in(layout: &str, shift: Vec3, edge_holes: usize) {
    let modules = stages::stage5::STAGE.modules;
    let lecture = raystages::scenes::program_16_5();
    let mut scene = Scene::lecture();
    scene.materials = lecture.materials.clone();
    let s0 = lecture.spheres[0];
    scene.sphere(s0.center + shift, s0.radius, s0.material);
    // Program 16.5's box, moved with the scene.
    scene.oriented_box(
        vec3(-0.5, -0.5, -1.0),
        vec3(0.5, 0.5, 1.0),
        vec3(-1.0, -0.5, 1.0) + shift,
        vec3(10.0, 70.0, 55.0),
        lecture.boxes[0].material,
    );
    let features = Composition::from_modules(modules);
    let mut rng = raystages::rng::SplitMix64(7);
    let sphere = scene.spheres[0];
    let c = sphere.center.as_dvec3();
    let eye = DVec3::new(0.0, 0.0, 5.0) + shift.as_dvec3();
    let axis = (c - eye).normalize();
    let (u, v) = axis.any_orthonormal_pair();
    let mut rays = Vec::new();
    // Aim just inside the silhouette: tangent rays at 1 - 1e-4 of the angular radius.
    for _ in 0..2000 {
        let a = rng.next_f64() * std::f64::consts::TAU;
        let dist = (c - eye).length();
        let s = f64::from(sphere.radius) * (1.0 - 1e-4) / dist;
        let dir = (axis + (u * a.cos() + v * a.sin()) * s).normalize();
        rays.push(ProbeRay::new(eye.as_vec3().to_array(), dir.as_vec3().to_array()));
    }
    // Along the box's edges: from the eye towards points on its edges.
    let b = scene.boxes[0];
    for _ in 0..2000 {
        let mut p = [0.0f32; 3];
        let fixed = (rng.next_f64() * 3.0) as usize % 3;
        for (k, q) in p.iter_mut().enumerate() {
            *q = if k == fixed {
                b.mins[k] + (b.maxs[k] - b.mins[k]) * rng.next_f64() as f32
            } else if rng.next_f64() < 0.5 {
                b.mins[k]
            } else {
                b.maxs[k]
            };
        }
        let world = b.world_from_box.as_dmat4().transform_point3(Vec3::from(p).as_dvec3());
        let dir = (world - eye).normalize();
        rays.push(ProbeRay::new(eye.as_vec3().to_array(), dir.as_vec3().to_array()));
    }
    for method in [Method::Lecture, Method::Robust] {
        let hits = run(modules, &scene, method, ProbeKind::Hit, &rays);
        let nan = hits.iter().filter(|h| h.object >= 0 && !finite(h)).count();
        // A hole: the f64 reference hits, the GPU misses.
        let holes = |range: std::ops::Range<usize>| {
            rays[range.clone()]
                .iter()
                .zip(&hits[range])
                .filter(|(r, h)| {
                    let truth = reference::closest_hit::<f64>(
                        features,
                        &scene,
                        dvec3(r.origin).to_array(),
                        dvec3(r.dir).to_array(),
                        reference::Method::Robust,
                    );
                    truth.is_some() && h.object < 0
                })
                .count()
        };
        let (silhouette, edges) = (holes(0..2000), holes(2000..4000));
        let edge_hits = hits[2000..].iter().filter(|h| h.object >= 0).count();
        println!(
            "{layout:>6}, {:8}: NaN {nan}, silhouette holes {silhouette} of 2000, edge holes {edges} of 2000 ({edge_hits} edge rays hit)",
            method.name()
        );
        assert_eq!(nan, 0, "{layout}, {}: no NaN at grazing hits", method.name());
        // Silhouette holes measured 0 on lavapipe, which is deterministic; 1% elsewhere. The edge
        // rays are aimed exactly at an edge, where entering and leaving coincide: hit or miss is
        // decided by the last bit in f32 as in f64, and on lavapipe both methods miss the same
        // ones that f64 hits.
        let allowed = if gpu().is_reference() { 0 } else { 2000 / 100 };
        assert!(
            silhouette <= allowed,
            "{layout}, {}: at most {allowed} holes at the silhouette, got {silhouette}",
            method.name()
        );
        if gpu().is_reference() {
            assert!(
                edges.abs_diff(edge_holes) <= edge_holes / 20,
                "{layout}, {}: {edges} edge holes, measured {edge_holes}",
                method.name()
            );
        }
    }
}

/// The robust method puts a sphere's hit point back on the sphere. Seen from 1e4 radii away,
/// o + t d carries an error of about t ulps, a ten-thousandth of the radius; the point put
/// back, c + r n, is within a few ulps of r of the surface. (The shadow and secondary rays start
/// from this point, so its error is what their offset must beat.)
#[test]
fn robust_sphere_hits_lie_on_the_sphere() {
    let modules = stages::stage4::STAGE.modules;
    let mut scene = Scene::lecture();
    let m = scene.material(Material::lecture(Vec3::ONE));
    let center = vec3(0.3, -0.2, 0.1);
    scene.sphere(center, 1.0, m);
    let origin = vec3(6000.0, 4000.0, 6500.0);
    let mut rng = raystages::rng::SplitMix64(5);
    let rays: Vec<ProbeRay> = (0..1000)
        .map(|_| {
            let aim = DVec3::from_array([0.0, 1.0, 2.0].map(|_| 0.7 * (2.0 * rng.next_f64() - 1.0)));
            let to = center.as_dvec3() + aim - origin.as_dvec3();
            ProbeRay::new(origin.to_array(), unit(to).as_vec3().to_array())
        })
        .collect();
    let off_surface = |method| {
        let hits = run(modules, &scene, method, ProbeKind::Hit, &rays);
        let off: Vec<f64> = hits
            .iter()
            .filter(|h| h.object >= 0)
            .map(|h| ((dvec3(h.p) - center.as_dvec3()).length() - 1.0).abs())
            .collect();
        (off.len(), off.into_iter().fold(0.0, f64::max))
    };
    let ((n_lecture, lecture), (n_robust, robust)) = (off_surface(Method::Lecture), off_surface(Method::Robust));
    println!(
        "hit points' distance from a unit sphere seen from 1e4 away: lecture {lecture:.1e} ({n_lecture} hits), robust {robust:.1e} ({n_robust} hits)"
    );
    assert!(n_robust > 500, "most rays hit ({n_robust})");
    assert!(
        robust < 8.0 * f64::from(f32::EPSILON),
        "robust points are {robust:e} off the sphere"
    );
    assert!(lecture > 1e-5, "the case is hard for o + t d ({lecture:e})");
}

/// The f32 reference is the shaders' arithmetic, robust sphere roots included: where the
/// lecture's formula is already broken (a sphere 1e4 radii away), the reference's f32 path and
/// the GPU agree ray for ray on hit or miss, and on t to a few ulps. (The f64 reference cannot
/// tell the two formulas apart, so a wrong robust path there would pass every other test.)
#[test]
fn the_f32_reference_has_the_shaders_robust_roots() {
    let modules = stages::stage4::STAGE.modules;
    let features = Composition::from_modules(modules);
    for distance in [1e4f32, 1e5] {
        let mut scene = Scene::lecture();
        let m = scene.material(Material::lecture(Vec3::ONE));
        scene.sphere(vec3(0.0, 0.0, -distance), 1.0, m);
        let mut rng = raystages::rng::SplitMix64(11);
        let rays: Vec<ProbeRay> = (0..2000)
            .map(|_| {
                let (a, rho) = (rng.next_f64() * std::f64::consts::TAU, 1.2 * rng.next_f64().sqrt());
                let d = unit(DVec3::new(rho * a.cos(), rho * a.sin(), -f64::from(distance)));
                ProbeRay::new([0.0; 3], d.as_vec3().to_array())
            })
            .collect();
        let hits = run(modules, &scene, Method::Robust, ProbeKind::Hit, &rays);
        let (mut disagree, mut worst) = (0, 0.0f64);
        let mut lecture_wrong = 0;
        for (r, h) in rays.iter().zip(&hits) {
            let dir = dvec3(r.dir).to_array();
            let cpu = reference::closest_hit::<f32>(features, &scene, [0.0; 3], dir, Method::Robust);
            let lecture = reference::closest_hit::<f32>(features, &scene, [0.0; 3], dir, Method::Lecture);
            if cpu.is_some() != (h.object >= 0) {
                disagree += 1;
            }
            if lecture.is_some() != cpu.is_some() {
                lecture_wrong += 1;
            }
            if let Some((t, _, _)) = cpu.filter(|_| h.object >= 0) {
                worst = worst.max(((t - f64::from(h.t)) / t).abs());
            }
        }
        println!(
            "sphere at {distance:e}: f32 reference against the GPU, robust: {disagree} of 2000 disagree, \
             worst t {worst:.1e}; the lecture's formula differs on {lecture_wrong}"
        );
        assert_eq!(disagree, 0, "the f32 reference's robust roots are not the shader's");
        assert!(worst < 4.0 * f64::from(f32::EPSILON), "t differs by {worst:e}");
        assert!(
            lecture_wrong > 100,
            "the case must be one the lecture's formula gets wrong"
        );
    }
}
