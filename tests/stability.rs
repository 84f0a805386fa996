//! Stability where methods fail. Each case runs the stage's own WGSL on the GPU (through a probe
//! or a render), compares it with the f64 reference or with exact geometry, prints its figures,
//! and asserts both that the lecture's method fails where it fails and that the robust one holds.

mod common;

use common::{gpu, stages};
use glam::{Vec3, vec3};
use raystages::{Material, Method, RenderOptions, Scene, Tracer};
use raystages_lab::probe::{
    Layout, ProbeHit, ProbeKind, ProbeRay, SweepPoint, f32_ulp, far_sphere_sweep, float_behaviour, probe,
};
use raystages_lab::reference::{self, Features};

fn run(
    modules: &[raystages::shader::Module],
    scene: &Scene,
    method: Method,
    kind: ProbeKind,
    rays: &[ProbeRay],
) -> Vec<ProbeHit> {
    probe(gpu(), modules, scene, method, kind, rays).unwrap_or_else(|e| panic!("{e}"))
}

fn finite(h: &ProbeHit) -> bool {
    h.t.is_finite() && h.n.iter().all(|c| c.is_finite())
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}

/// A sphere of radius 1 at distance D from the rays' origin, for D from 2 to 1e6, in three
/// layouts (see [`far_sphere_sweep`]: the truth is exact, in f64, for the very f32 origin,
/// direction and centre the GPU has). The lecture's b^2 - 4ac loses the discriminant to
/// cancellation as D^2 grows; the perpendicular-distance form keeps it until f32 cannot place
/// the ray itself: in every layout it gets right every ray that passes the silhouette by more
/// than 8 ulps of |o - c|, and its 1%-break distance is at least 100 times the lecture's.
#[test]
fn far_spheres() {
    let modules = stages::stage4::STAGE.modules;
    let distances = [2.0, 10.0, 100.0, 1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6];
    for layout in Layout::ALL {
        let sweep = |method| {
            far_sphere_sweep(gpu(), modules, &distances, 4000, method, layout).unwrap_or_else(|e| panic!("{e}"))
        };
        let (lecture, robust) = (sweep(Method::Lecture), sweep(Method::Robust));
        println!("sphere {}:", layout.name());
        println!(
            "{:>9} {:>10} {:>30} {:>30}",
            "D/r", "unresolved", "lecture: wrong (resolved), t err", "robust: wrong (resolved), t err"
        );
        for (l, r) in lecture.iter().zip(&robust) {
            println!(
                "{:>9.0e} {:>9.2}%   {:>8.3}% ({:>4}), {:>9.2e}   {:>8.3}% ({:>4}), {:>9.2e}",
                l.distance,
                100.0 * l.unresolved,
                100.0 * l.wrong,
                l.wrong_resolved,
                l.t_error,
                100.0 * r.wrong,
                r.wrong_resolved,
                r.t_error
            );
        }
        // Broken: over 1% of rays hit where they miss or the reverse, or t off by 1e-3.
        let breaks = |s: &[SweepPoint]| {
            s.iter()
                .find(|p| p.wrong > 0.01 || p.t_error > 1e-3)
                .map(|p| p.distance)
        };
        let (lb, rb) = (breaks(&lecture), breaks(&robust));
        println!("breaks at D/r = lecture {lb:?}, robust {rb:?}");
        let lb = lb.expect("the lecture's quadratic breaks somewhere in 2..1e6");
        assert!(
            (1e3..=3e3).contains(&lb),
            "{}: the lecture's discriminant breaks at D/r 1e3 to 3e3 (got {lb})",
            layout.name()
        );
        assert!(
            rb.is_none_or(|d| d >= 100.0 * lb),
            "{}: the robust form breaks 100 times later than the lecture's at least ({rb:?} against {lb})",
            layout.name()
        );
        for (l, r) in lecture.iter().zip(&robust) {
            let at = format!("{} at {:e}", layout.name(), r.distance);
            assert_eq!(r.wrong_resolved, 0, "{at}: the robust form gets a resolvable ray wrong");
            assert!(r.wrong <= l.wrong, "{at}: robust worse than the lecture's");
            // The rays f32 cannot resolve: those aimed within 8 ulps of D of the silhouette (of
            // radius 1), among rays aimed evenly at a disc of radius 1.2; to three standard
            // deviations of 4000 rays.
            let w = 8.0 * f32_ulp(r.distance);
            let band = ((1.0 + w).min(1.2).powi(2) - (1.0 - w).max(0.0).powi(2)) / 1.44;
            assert!(
                (r.unresolved - band).abs() <= 3.0 * (band * (1.0 - band) / 4000.0).sqrt() + 1e-3,
                "{at}: {:.3}% of rays unresolved, the band predicts {:.3}%",
                100.0 * r.unresolved,
                100.0 * band
            );
            // The robust roots' median relative error: measured 1.6e-8 to 5.5e-8 at every
            // distance; the lecture's grows with D until it breaks (1.6e-5 and more at 1e3).
            assert!(r.t_error < 7e-8, "{at}: robust t error {}", r.t_error);
            if l.distance >= 1e3 && l.distance <= 1e4 {
                assert!(l.t_error > 1e-5, "{at}: lecture t error {}", l.t_error);
            }
            // Past its break, the lecture's misses about a third of the rays (measured 28.3% to
            // 32.9%).
            if l.distance >= 3e3 {
                assert!((0.25..0.36).contains(&l.wrong), "{at}: lecture wrong {}", l.wrong);
            }
        }
    }
}

/// A rotated box (half-sizes 1, 0.6 and 0.8, turned by (10, 70, 55) degrees) at distance D from
/// the rays' origin, in the far-sphere sweep's three layouts: 2000 seeded rays aimed at a disc of
/// 1.5 around its centre, against the independent oracle. A ray whose answer changes when its
/// direction turns by 8 ulps of D over D, in any of four ways, is one f32 cannot resolve; every
/// other ray must be right. Slabs do not cancel as b^2 - 4ac does, so both methods hold.
#[test]
fn far_boxes() {
    let modules = stages::stage5::STAGE.modules;
    println!(
        "{:>20} {:>7} {:>11} {:>22} {:>22}",
        "layout", "D", "unresolved", "lecture: wrong (resolved)", "robust: wrong (resolved)"
    );
    for layout in Layout::ALL {
        for distance in [10.0, 1e3, 1e5, 1e6] {
            let o = glam::DVec3::from_array(layout.origin()).as_vec3();
            let axis = glam::DVec3::from_array(layout.axis());
            let c = (o.as_dvec3() + axis * distance).as_vec3();
            let mut scene = Scene::lecture();
            let m = scene.material(Material::lecture(Vec3::ONE));
            scene.oriented_box(
                vec3(-1.0, -0.6, -0.8),
                vec3(1.0, 0.6, 0.8),
                c,
                vec3(10.0, 70.0, 55.0),
                m,
            );
            let (u, v) = axis.any_orthonormal_pair();
            let mut rng = raystages::rng::SplitMix64(11);
            let turn = 8.0 * f32_ulp(distance) / distance;
            let (mut rays, mut truth) = (Vec::new(), Vec::new());
            for _ in 0..2000 {
                let (a, rho) = (rng.next_f64() * std::f64::consts::TAU, 1.5 * rng.next_f64().sqrt());
                let aim = c.as_dvec3() + (u * a.cos() + v * a.sin()) * rho - o.as_dvec3();
                let dir = aim.normalize().as_vec3();
                let (o64, d64) = (o.as_dvec3(), dir.as_dvec3());
                let hits = |d: glam::DVec3| oracle_hit(&scene, o64.to_array(), d.to_array()).is_some();
                let answer = hits(d64);
                let unresolved = [u, -u, v, -v].iter().any(|&w| hits(d64 + w * turn) != answer);
                truth.push((answer, unresolved));
                rays.push(ProbeRay::new(o.to_array(), dir.to_array()));
            }
            let unresolved = truth.iter().filter(|t| t.1).count();
            let wrong = |method| {
                let hits = run(modules, &scene, method, ProbeKind::Hit, &rays);
                let all = hits.iter().zip(&truth).filter(|(h, t)| (h.object >= 0) != t.0).count();
                let resolved = hits
                    .iter()
                    .zip(&truth)
                    .filter(|(h, t)| !t.1 && (h.object >= 0) != t.0)
                    .count();
                (all, resolved)
            };
            let (lecture, robust) = (wrong(Method::Lecture), wrong(Method::Robust));
            let share = |n: usize| 100.0 * n as f64 / 2000.0;
            println!(
                "{:>20} {distance:>7.0e} {:>10.2}% {:>15.2}% ({:>3}) {:>15.2}% ({:>3})",
                layout.name(),
                share(unresolved),
                share(lecture.0),
                lecture.1,
                share(robust.0),
                robust.1
            );
            let at = format!("{} at {distance:e}", layout.name());
            assert!(truth.iter().filter(|t| t.0).count() > 500, "{at}: too few rays hit");
            assert_eq!((lecture.1, robust.1), (0, 0), "{at}: a resolvable ray is wrong");
            // Both methods miss the same rays (measured), all in the band of 8 ulps of D about
            // the outline: none at 10, 0.1-0.15% at 1e3, 12.7-14.1% at 1e5, 79-85% at 1e6.
            assert_eq!(lecture.0, robust.0, "{at}: the methods differ");
            let band = match distance {
                10.0 => 0.0..=0.0,
                1e3 => 0.05..=0.25,
                1e5 => 11.0..=16.0,
                _ => 76.0..=88.0,
            };
            assert!(
                band.contains(&share(unresolved)),
                "{at}: {}% unresolved",
                share(unresolved)
            );
        }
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
    let features = Features::from_modules(modules);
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

/// The shadow and far-box studies' oracle, which shares no code with the shaders or the
/// reference tracer: the exact closest hit of a ray on the scene's spheres and boxes (aligned or
/// oriented), in f64, for the f32
/// ray the GPU traces with its direction renormalised, and the hit point put back on the
/// surface. It returns (t, the point, the unit outward normal, the object as `ray.wgsl` numbers
/// it).
fn oracle_hit(scene: &Scene, o: [f64; 3], d: [f64; 3]) -> Option<(f64, [f64; 3], [f64; 3], i32)> {
    let d = normalize(d);
    let mut best: Option<(f64, [f64; 3], [f64; 3], i32)> = None;
    let mut keep = |t: f64, p: [f64; 3], n: [f64; 3], id: i32| {
        if t > 0.0 && best.is_none_or(|b| t < b.0) {
            best = Some((t, p, n, id));
        }
    };
    for (i, s) in scene.spheres.iter().enumerate() {
        let (c, r) = (s.center.as_dvec3().to_array(), f64::from(s.radius));
        let oc = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
        let perp = [oc[0] - b * d[0], oc[1] - b * d[1], oc[2] - b * d[2]];
        let disc = r * r - (perp[0] * perp[0] + perp[1] * perp[1] + perp[2] * perp[2]);
        if disc < 0.0 {
            continue;
        }
        let q = -(b + disc.sqrt().copysign(b));
        let cc = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
        for t in [cc / q, q] {
            let n = normalize([o[0] + t * d[0] - c[0], o[1] + t * d[1] - c[1], o[2] + t * d[2] - c[2]]);
            keep(t, [c[0] + r * n[0], c[1] + r * n[1], c[2] + r * n[2]], n, i as i32);
        }
    }
    for (i, b) in scene.boxes.iter().enumerate() {
        // In the box's space, through its f32 box_from_world (the identity for an aligned box)
        // taken exactly in f64: each face plane in turn, where the ray crosses it, inside the
        // face's rectangle.
        let (lo, hi) = (b.mins.as_dvec3().to_array(), b.maxs.as_dvec3().to_array());
        let m = b.box_from_world.as_dmat4();
        let ol = m.transform_point3(glam::DVec3::from_array(o)).to_array();
        let dl = m.transform_vector3(glam::DVec3::from_array(d)).to_array();
        for axis in 0..3 {
            if dl[axis] == 0.0 {
                continue;
            }
            for (plane, outward) in [(lo[axis], -1.0), (hi[axis], 1.0)] {
                let t = (plane - ol[axis]) / dl[axis];
                let mut q = [ol[0] + t * dl[0], ol[1] + t * dl[1], ol[2] + t * dl[2]];
                q[axis] = plane;
                if (0..3).all(|k| k == axis || (lo[k]..=hi[k]).contains(&q[k])) {
                    let mut n = glam::DVec3::ZERO;
                    n[axis] = outward;
                    // Normals go back with the transpose of box_from_world.
                    let n = m.transpose().transform_vector3(n).normalize().to_array();
                    let p = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
                    keep(t, p, n, raystages::scene::OBJECT_BOX + i as i32);
                }
            }
        }
    }
    best
}

/// Whether the light reaches `p` (on a surface with outward normal `n`), by the oracle, or None
/// where f32 inputs cannot settle it: where the answer changes when the light moves by 1e-4 of
/// its distance (a shadow ray that grazes an edge), or when the point moves 8 ulps of its
/// largest coordinate off the surface (a point so near the terminator of a curved surface that
/// its shadow ray grazes the surface itself within the point's own rounding).
fn oracle_lit(scene: &Scene, p: [f64; 3], n: [f64; 3]) -> Option<bool> {
    let light = scene.light.position.as_dvec3().to_array();
    let dist = ((0..3).map(|k| (light[k] - p[k]).powi(2)).sum::<f64>()).sqrt();
    let nudge = 1e-4 * dist;
    let lift = 8.0 * f32_ulp(p.iter().fold(0.0f64, |m, c| m.max(c.abs())));
    let first = lit_from(scene, p, n, light, None);
    let nudged = (0..6).map(|i| {
        let mut to = light;
        to[i / 2] += if i % 2 == 0 { nudge } else { -nudge };
        lit_from(scene, p, n, to, None)
    });
    let lifted = lit_from(scene, p, n, light, Some(lift));
    (nudged.into_iter().all(|a| a == first) && lifted == first).then_some(first)
}

/// Whether a ray from `p` towards `light` meets nothing nearer. With `lift` None, the point is
/// on the surface: a light behind it is shadowed by the surface itself, and the ray starts a
/// negligible step off it; with `Some(h)`, the ray starts h off the surface, as any ray would.
fn lit_from(scene: &Scene, p: [f64; 3], n: [f64; 3], light: [f64; 3], lift: Option<f64>) -> bool {
    let to_light = [light[0] - p[0], light[1] - p[1], light[2] - p[2]];
    let dist = (to_light.iter().map(|c| c * c).sum::<f64>()).sqrt();
    let facing = n[0] * to_light[0] + n[1] * to_light[1] + n[2] * to_light[2];
    if lift.is_none() && facing <= 0.0 {
        return false;
    }
    let step = lift.unwrap_or(1e-9 * dist.max(p.iter().fold(0.0f64, |m, c| m.max(c.abs()))));
    let start = [p[0] + step * n[0], p[1] + step * n[1], p[2] + step * n[2]];
    let to_light = [light[0] - start[0], light[1] - start[1], light[2] - start[2]];
    let dist = (to_light.iter().map(|c| c * c).sum::<f64>()).sqrt();
    oracle_hit(scene, start, to_light).is_none_or(|(t, ..)| t >= dist)
}

/// Shadow rays, both ways, against the independent oracle above: acne (a lit point shown in
/// shadow, the shadow ray hitting the surface it leaves) and lost shadows (a shadowed point shown
/// lit, the shadow ray starting past what shadows it), in stage 4's scene (stage 5's for the
/// rotated box) in five layouts, scaled from 1e-4 to 1e7. Points where the GPU and the oracle see
/// different objects (silhouettes), and points on a box's edge or whose shadow ray grazes one
/// (which f32 inputs cannot settle), are left out and counted. The lecture's fixed step of 0.01
/// is too short far from the origin and too long at small scales. The robust step, past each hit
/// point's own error bound, has neither acne nor lost shadows at any scale in any layout.
#[test]
fn shadow_acne() {
    println!(
        "{:>12} {:>7} {:>6} {:>8} {:>22} {:>22}",
        "layout", "scale", "lit", "shadowed", "lecture: acne, lost", "robust: acne, lost"
    );
    let mut rows = Vec::new();
    for layout in ShadowLayout::ALL {
        for scale in SHADOW_SCALES {
            let study = ShadowStudy::new(layout, scale);
            let (lecture, robust) = (study.errors(Method::Lecture), study.errors(Method::Robust));
            println!(
                "{:>12} {scale:>7.0e} {:>6} {:>8} {:>10.2}%, {:>8.2}% {:>10.2}%, {:>8.2}%   (on an edge or grazing: {}; other object: {}, {})",
                layout.name(),
                study.lit,
                study.shadowed,
                100.0 * lecture.acne,
                100.0 * lecture.lost,
                100.0 * robust.acne,
                100.0 * robust.lost,
                study.unsettled,
                lecture.other,
                robust.other,
            );
            assert!(
                study.lit > 600 && study.shadowed > 200,
                "{} at {scale:e}: both kinds of point are there ({}, {})",
                layout.name(),
                study.lit,
                study.shadowed
            );
            assert!(
                lecture.other < 150 && robust.other < 150,
                "{} at {scale:e}: the GPU and the oracle see the same objects ({}, {})",
                layout.name(),
                lecture.other,
                robust.other
            );
            rows.push((layout, scale, lecture, robust));
        }
    }
    for &(layout, scale, lecture, robust) in &rows {
        let at = format!("{} at scale {scale:e}", layout.name());
        // The target is no acne and no lost shadow from 1e-3 to 1e6; measured, none at all, so
        // the robust method is never worse than the lecture's in any cell.
        assert_eq!(
            (robust.acne, robust.lost),
            (0.0, 0.0),
            "{at}: the robust method has acne or loses shadows"
        );
        let (_, figures) = LECTURE_SHADOWS.iter().find(|f| f.0 == layout).expect("every layout");
        let want = figures[SHADOW_SCALES
            .iter()
            .position(|&s| s == scale)
            .expect("a scale of the list")];
        for (what, got, want) in [("acne", lecture.acne, want.0), ("lost", lecture.lost, want.1)] {
            // Each share within a fifth of what was measured, and a quarter of a percentage
            // point (a few of the thousand or so lit points, one or two of the shadowed ones).
            assert!(
                (got - want).abs() <= 0.0025 + 0.2 * want,
                "{at}: the lecture's {what} is {:.2}%, measured {:.2}%",
                100.0 * got,
                100.0 * want
            );
        }
    }
}

/// The robust claim at 16 times the rays: 384 x 384 primary rays, each jittered (seeded) inside
/// its pixel, in every layout at every scale, and in eight seeded random rotations of stage 5's
/// scene (moved off the axes) about a general axis: the robust method has no acne and loses no
/// shadow. Through pixel corners, 96 x 96 or 384 x 384, it lost 6-9 shadows at every scale of
/// the rotated box before light_visible took a face turned away from the light as shadowed: its
/// shadow ray, started off the face within a few ulps of an edge, passed the edge to the light.
#[test]
fn robust_shadows_hold_at_384_rays_jittered() {
    let mut rng = raystages::rng::SplitMix64(384);
    let mut cases: Vec<(ShadowLayout, Option<(Vec3, f32)>)> = ShadowLayout::ALL.iter().map(|&l| (l, None)).collect();
    for _ in 0..8 {
        let axis = vec3(rng.next_f64() as f32, rng.next_f64() as f32, rng.next_f64() as f32) * 2.0 - Vec3::ONE;
        let angle = (rng.next_f64() * std::f64::consts::TAU) as f32;
        cases.push((ShadowLayout::RotatedMoved, Some((axis.normalize(), angle))));
    }
    let (mut points, mut shadowed) = (0, 0);
    let (mut fewest_lit, mut most_other, mut most_unsettled) = (usize::MAX, 0, 0);
    for (i, &(layout, rotation)) in cases.iter().enumerate() {
        for (k, &scale) in SHADOW_SCALES.iter().enumerate() {
            let sampling = Sampling {
                n: 384,
                jitter: Some((i * SHADOW_SCALES.len() + k) as u64),
                rotation,
            };
            let study = ShadowStudy::sampled(layout, scale, sampling);
            let robust = study.errors(Method::Robust);
            let at = format!("{} rotated {rotation:?} at scale {scale:e}", layout.name());
            // Enough lit and shadowed points to count (at least 13,470 lit in a case, measured),
            // almost none the GPU and the oracle see on other objects (a ray the GPU missed
            // would otherwise count as no error; measured 1 at most), and few left unsettled at
            // edges (83 at most).
            assert!(
                study.lit > 9_600 && study.shadowed > 2_000,
                "{at}: {} lit and {} shadowed points",
                study.lit,
                study.shadowed
            );
            assert!(robust.other <= 10, "{at}: {} points on other objects", robust.other);
            assert!(study.unsettled < 200, "{at}: {} points left unsettled", study.unsettled);
            assert_eq!((robust.acne, robust.lost), (0.0, 0.0), "{at}: acne or lost shadows");
            points += study.lit + study.shadowed;
            shadowed += study.shadowed;
            fewest_lit = fewest_lit.min(study.lit);
            most_other = most_other.max(robust.other);
            most_unsettled = most_unsettled.max(study.unsettled);
        }
    }
    println!(
        "{} cases, {points} settled points ({shadowed} shadowed): no acne, no lost shadow; at least \
         {fewest_lit} lit points a case, at most {most_other} on other objects and {most_unsettled} unsettled",
        cases.len() * SHADOW_SCALES.len()
    );
}

/// Where a robust ray leaves a surface: the hit point's error bound holds (the exact distance of
/// the GPU's point from the surface it hit is within it), and the next ray's origin is at least
/// that bound off the point along the normal, on the side the normal faces. Every hit of the
/// acne study's primary rays, in every layout and at every scale.
#[test]
fn robust_rays_leave_past_the_error_bound() {
    println!(
        "{:>12} {:>7} {:>6} {:>22}",
        "layout", "scale", "hits", "worst error / bound"
    );
    for layout in ShadowLayout::ALL {
        for scale in SHADOW_SCALES {
            let study = ShadowStudy::new(layout, scale);
            let hits = run(study.modules, &study.scene, Method::Robust, ProbeKind::Hit, &study.rays);
            let (mut checked, mut worst) = (0, 0.0f64);
            for (i, h) in hits.iter().enumerate() {
                let Some((id, _)) = study.truth[i] else { continue };
                if h.object != id {
                    continue;
                }
                checked += 1;
                let p = h.p.map(f64::from);
                let n = h.n.map(f64::from);
                let err = h.err.map(f64::from);
                let spawn = h.spawn.map(f64::from);
                let bound = (0..3).map(|k| n[k].abs() * err[k]).sum::<f64>();
                let off = surface_distance(&study.scene, id, [p[0], p[1], p[2]]);
                worst = worst.max(off / bound.max(1e-30));
                assert!(
                    off <= bound,
                    "{} at {scale:e}, ray {i}: the point is {off:e} off its surface, beyond its bound {bound:e}",
                    layout.name()
                );
                let step = (0..3).map(|k| (spawn[k] - p[k]) * n[k]).sum::<f64>();
                assert!(
                    step >= bound,
                    "{} at {scale:e}, ray {i}: the next ray starts {step:e} off, short of the bound {bound:e}",
                    layout.name()
                );
            }
            println!("{:>12} {scale:>7.0e} {checked:>6} {worst:>22.3}", layout.name());
            assert!(checked > 1000, "{} at {scale:e}: {checked} hits", layout.name());
            // Conservative (above), but not loose: measured 0.23 to 0.81 of the bound.
            assert!(
                worst >= 0.2,
                "{} at {scale:e}: the worst error is only {worst} of the bound",
                layout.name()
            );
        }
    }
}

/// The exact (f64) distance of `p` from the surface of object `id`, as the GPU has it in f32.
fn surface_distance(scene: &Scene, id: i32, p: [f64; 3]) -> f64 {
    let p = glam::DVec3::from_array(p);
    if id < raystages::scene::OBJECT_BOX {
        let s = scene.spheres[(id - raystages::scene::OBJECT_SPHERE) as usize];
        return ((p - s.center.as_dvec3()).length() - f64::from(s.radius)).abs();
    }
    let b = scene.boxes[(id - raystages::scene::OBJECT_BOX) as usize];
    let q = b.box_from_world.as_dmat4().transform_point3(p);
    let (lo, hi) = (b.mins.as_dvec3(), b.maxs.as_dvec3());
    // The nearest face plane (box_from_world is rigid, so box-space distances are world ones).
    (0..3)
        .map(|k| (q[k] - lo[k]).abs().min((q[k] - hi[k]).abs()))
        .fold(f64::INFINITY, f64::min)
}

const SHADOW_SCALES: [f32; 10] = [1e-4, 1e-3, 1e-2, 1.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7];

/// One layout and scale of the shadow studies: the scene, stage 4's or 5's modules, 96 x 96
/// primary rays, and the oracle's answer for each: (object, lit or not or unsettled), None for a
/// miss.
struct ShadowStudy {
    modules: &'static [raystages::shader::Module],
    scene: Scene,
    rays: Vec<ProbeRay>,
    truth: Vec<Option<(i32, Option<bool>)>>,
    lit: usize,
    shadowed: usize,
    unsettled: usize,
}

/// How one method fared in a [`ShadowStudy`].
#[derive(Clone, Copy, Debug)]
struct ShadowErrors {
    /// Lit points shown in shadow, a share of the lit points.
    acne: f64,
    /// Shadowed points shown lit, a share of the shadowed points.
    lost: f64,
    /// Points where the GPU saw another object than the oracle (or none).
    other: usize,
}

/// How a [`ShadowStudy`] samples its scene: n x n primary rays, through the pixels' corners or
/// jittered inside them (seeded), with the whole scene rotated about its centre or not.
#[derive(Clone, Copy, Debug)]
struct Sampling {
    n: u32,
    jitter: Option<u64>,
    /// A unit axis and an angle in radians.
    rotation: Option<(Vec3, f32)>,
}

impl Sampling {
    /// The lecture's rays: 96 x 96 pixel corners.
    const CORNERS: Sampling = Sampling {
        n: 96,
        jitter: None,
        rotation: None,
    };
}

impl ShadowStudy {
    fn new(layout: ShadowLayout, scale: f32) -> ShadowStudy {
        ShadowStudy::sampled(layout, scale, Sampling::CORNERS)
    }

    fn sampled(layout: ShadowLayout, scale: f32, sampling: Sampling) -> ShadowStudy {
        let shift = layout.shift() * scale;
        let rotated = layout == ShadowLayout::RotatedMoved;
        let lecture = if rotated {
            raystages::scenes::program_16_5()
        } else {
            raystages::scenes::program_16_2()
        };
        let mut scene = Scene::lecture();
        scene.materials = lecture.materials.clone();
        scene.camera.world_from_camera = glam::Mat4::from_translation(vec3(0.0, 0.0, 5.0 * scale) + shift);
        scene.light.position = lecture.light.position * scale + shift;
        for s in &lecture.spheres {
            scene.sphere(s.center * scale + shift, s.radius * scale, s.material);
        }
        if layout == ShadowLayout::Ground {
            // A ground 100 times the scene's size, under the box, with its top at y = 0.
            let r = 100.0 * scale;
            scene.sphere(vec3(0.0, -r, 0.0), r, lecture.boxes[0].material);
        }
        for b in &lecture.boxes {
            if rotated {
                // Program 16.5's box, scaled about its own centre and moved with the scene.
                let (mins, maxs) = (b.mins * scale, b.maxs * scale);
                scene.oriented_box(
                    mins,
                    maxs,
                    vec3(-1.0, -0.5, 1.0) * scale + shift,
                    vec3(10.0, 70.0, 55.0),
                    b.material,
                );
            } else {
                scene.aabb(b.mins * scale + shift, b.maxs * scale + shift, b.material);
            }
        }
        if let Some((axis, angle)) = sampling.rotation {
            rotate_about(&mut scene, shift, glam::Mat4::from_axis_angle(axis, angle));
        }
        let n = sampling.n;
        let mut jitter = sampling.jitter.map(raystages::rng::SplitMix64);
        let rays: Vec<ProbeRay> = (0..n * n)
            .map(|i| {
                let offset = jitter.as_mut().map_or((0.0, 0.0), |j| (j.next_f64(), j.next_f64()));
                let (o, d) = reference::primary_ray_at(&scene, i % n, i / n, n, n, offset);
                ProbeRay::new(o.map(|c| c as f32), d.map(|c| c as f32))
            })
            .collect();
        let truth: Vec<Option<(i32, Option<bool>)>> = rays
            .iter()
            .map(|r| {
                let (o, d) = (
                    [0, 1, 2].map(|k| f64::from(r.origin[k])),
                    [0, 1, 2].map(|k| f64::from(r.dir[k])),
                );
                let (_, p, n, id) = oracle_hit(&scene, o, d)?;
                // On a box's edge the point belongs to two faces, lit and unlit alike: within a
                // millionth of the scene's size, or within a few ulps of the point's coordinates,
                // where f32 cannot settle which face the GPU hits.
                let ulps = 8.0 * f32_ulp(p.iter().fold(0.0f64, |m, c| m.max(c.abs())));
                let on_edge = scene.boxes.iter().any(|b| {
                    let q = b.box_from_world.as_dmat4().transform_point3(glam::DVec3::from_array(p));
                    let (lo, hi) = (b.mins.as_dvec3(), b.maxs.as_dvec3());
                    let near = |a: f64, b: f64| (a - b).abs() <= (1e-6 * f64::from(scale)).max(ulps);
                    (0..3).filter(|&k| near(q[k], lo[k]) || near(q[k], hi[k])).count() >= 2
                });
                Some((id, if on_edge { None } else { oracle_lit(&scene, p, n) }))
            })
            .collect();
        let count = |want: Option<bool>| truth.iter().flatten().filter(|t| t.1 == want).count();
        ShadowStudy {
            modules: if rotated || sampling.rotation.is_some() {
                stages::stage5::STAGE.modules
            } else {
                stages::stage4::STAGE.modules
            },
            lit: count(Some(true)),
            shadowed: count(Some(false)),
            unsettled: count(None),
            scene,
            rays,
            truth,
        }
    }

    fn errors(&self, method: Method) -> ShadowErrors {
        let hits = run(self.modules, &self.scene, method, ProbeKind::Shadow, &self.rays);
        let (mut acne, mut lost, mut other) = (0, 0, 0);
        for (h, t) in hits.iter().zip(&self.truth) {
            match t {
                Some((id, _)) if *id != h.object => other += 1,
                None if h.object >= 0 => other += 1,
                Some((_, Some(true))) if h.lit == 0 => acne += 1,
                Some((_, Some(false))) if h.lit == 1 => lost += 1,
                _ => {}
            }
        }
        ShadowErrors {
            acne: acne as f64 / self.lit.max(1) as f64,
            lost: lost as f64 / self.shadowed.max(1) as f64,
            other,
        }
    }
}

/// The whole scene, camera and light too, turned by `rotation` about `centre`; its boxes become
/// oriented ones (stage 5's modules trace them).
fn rotate_about(scene: &mut Scene, centre: Vec3, rotation: glam::Mat4) {
    let about = glam::Mat4::from_translation(centre) * rotation * glam::Mat4::from_translation(-centre);
    scene.camera.world_from_camera = about * scene.camera.world_from_camera;
    scene.light.position = about.transform_point3(scene.light.position);
    for s in &mut scene.spheres {
        s.center = about.transform_point3(s.center);
    }
    for b in &mut scene.boxes {
        b.world_from_box = about * b.world_from_box;
        // The inverse from the inverse factors, as `scene::placement` builds it.
        let back = glam::Mat4::from_translation(centre) * rotation.transpose() * glam::Mat4::from_translation(-centre);
        b.box_from_world *= back;
    }
}

/// The shares of lit points shown in shadow (acne) and of shadowed points shown lit (lost).
type Shares = (f64, f64);

/// Where the shadow studies put the lecture's scene, all of it scaled by the study's scale.
#[derive(Clone, Copy, Debug, PartialEq)]
enum ShadowLayout {
    /// As the lecture has it, around the world origin, the box's faces on the axes' planes.
    AsIs,
    /// Moved off the axes by a hundred times its size.
    Moved,
    /// Moved down so that the box's top face is the plane y = 0.
    TopAtZero,
    /// On a ground sphere of 100 times its size whose top is at y = 0.
    Ground,
    /// Stage 5's rotated box beside the sphere, moved off the axes.
    RotatedMoved,
}

impl ShadowLayout {
    const ALL: [ShadowLayout; 5] = [
        ShadowLayout::AsIs,
        ShadowLayout::Moved,
        ShadowLayout::TopAtZero,
        ShadowLayout::Ground,
        ShadowLayout::RotatedMoved,
    ];

    fn name(self) -> &'static str {
        match self {
            ShadowLayout::AsIs => "as is",
            ShadowLayout::Moved => "moved",
            ShadowLayout::TopAtZero => "top at y=0",
            ShadowLayout::Ground => "ground",
            ShadowLayout::RotatedMoved => "rotated box",
        }
    }

    /// The scene's move, in units of the scale.
    fn shift(self) -> Vec3 {
        match self {
            ShadowLayout::AsIs => Vec3::ZERO,
            ShadowLayout::Moved | ShadowLayout::RotatedMoved => vec3(370.0, -130.0, 210.0),
            ShadowLayout::TopAtZero => vec3(0.0, -1.0, 0.0),
            ShadowLayout::Ground => vec3(0.0, 2.0, 0.0),
        }
    }
}

/// What `shadow_acne` measured on lavapipe for the lecture's method: (acne, lost) at each of
/// [`SHADOW_SCALES`]. Its 0.01 loses every shadow at 1e-4 and 1e-3 and half of them at 1e-2, and
/// puts lit points in shadow from 1e4 on (from 1e3 when the scene is moved or the box rotated).
/// The robust offset, past each hit's error bound, has neither in any cell.
const LECTURE_SHADOWS: [(ShadowLayout, [Shares; SHADOW_SCALES.len()]); 5] = [
    (
        ShadowLayout::AsIs,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.0089, 0.0),
            (0.1294, 0.0),
            (0.9323, 0.0),
            (0.8647, 0.0),
        ],
    ),
    (
        ShadowLayout::Moved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5),
            (0.0, 0.0126),
            (0.0, 0.0),
            (0.0126, 0.0),
            (0.8907, 0.0),
            (0.916, 0.0),
            (0.9071, 0.0),
            (0.8657, 0.0),
        ],
    ),
    (
        ShadowLayout::TopAtZero,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.0082, 0.0),
            (0.1271, 0.0),
            (0.9323, 0.0),
            (0.8647, 0.0),
        ],
    ),
    (
        ShadowLayout::Ground,
        [
            (0.0, 0.9779),
            (0.0, 0.8605),
            (0.0, 0.3438),
            (0.0, 0.0105),
            (0.0, 0.001),
            (0.001, 0.001),
            (0.3938, 0.0),
            (0.3203, 0.0),
            (0.7631, 0.0),
            (0.9197, 0.0),
        ],
    ),
    (
        ShadowLayout::RotatedMoved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0617, 0.8051),
            (0.0024, 0.1017),
            (0.0, 0.0),
            (0.0474, 0.0),
            (0.605, 0.0),
            (0.5338, 0.0),
            (0.5338, 0.0),
            (0.4614, 0.0),
        ],
    ),
];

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
    let features = Features::from_modules(modules);
    let mut rng = raystages::rng::SplitMix64(7);
    let sphere = scene.spheres[0];
    let c = sphere.center.as_dvec3();
    let eye = glam::DVec3::new(0.0, 0.0, 5.0) + shift.as_dvec3();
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
                        r.origin.map(f64::from)[..3].try_into().unwrap(),
                        r.dir.map(f64::from)[..3].try_into().unwrap(),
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
            let p = [
                r.origin[0] + h.t * r.dir[0],
                r.origin[1] + h.t * r.dir[1],
                r.origin[2] + h.t * r.dir[2],
            ];
            let radius = (p.iter().map(|c| c * c).sum::<f32>()).sqrt();
            let facing = h.n[0] * r.dir[0] + h.n[1] * r.dir[1] + h.n[2] * r.dir[2];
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
            Features::from_modules(stage9.modules),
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
    let features = Features::from_modules(stage.modules);
    let (mut deepest, mut fullest) = (0, 0);
    for depth in 1..=12 {
        let options = RenderOptions {
            width: 32,
            height: 32,
            max_depth: depth,
            threshold: 0.0,
            ..RenderOptions::default()
        };
        let entries = raystages::generated::stack_size(t.features(), t.scene(), options.max_depth);
        let counts = t
            .render(gpu(), &options)
            .and_then(|_| t.read_ray_counts(gpu()))
            .expect("renders");
        let rays = |stack_entries| {
            let o = reference::Options {
                stack_entries,
                ..reference::Options::from(&options)
            };
            reference::render::<f64>(features, &scene, &layers, &o)
                .hits
                .iter()
                .map(|h| h.rays)
                .collect::<Vec<u32>>()
        };
        let bounded = rays(None);
        let unbounded = rays(Some(16 * entries.max(1) as usize));
        assert_eq!(
            bounded, unbounded,
            "depth {depth}: the CPU's bounded stack dropped a ray"
        );
        assert_eq!(counts, unbounded, "depth {depth}: the GPU's stack dropped a ray");
        // The fewest entries that drop nothing: how full the stack actually gets.
        let needed = (0..=entries as usize)
            .find(|&k| rays(Some(k)) == unbounded)
            .expect("the bound itself drops nothing");
        let max = counts.iter().copied().max().unwrap_or(0);
        println!("depth {depth:2}: stack of {entries:2}, {needed} used at most, at most {max:3} rays in a pixel");
        deepest = deepest.max(max);
        fullest = fullest.max(needed);
    }
    assert!(
        deepest > 13,
        "the tree grows past what a single chain of mirrors reaches ({deepest})"
    );
    assert!(fullest >= 2, "some pixel keeps more than one ray waiting ({fullest})");
}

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
    let origin = [6000.0f32, 4000.0, 6500.0];
    let mut rng = raystages::rng::SplitMix64(5);
    let rays: Vec<ProbeRay> = (0..1000)
        .map(|_| {
            let aim = [0.0, 1.0, 2.0].map(|_| 0.7 * (2.0 * rng.next_f64() - 1.0));
            let to = [0, 1, 2].map(|k| f64::from(center[k]) + aim[k] - f64::from(origin[k]));
            ProbeRay::new(origin, normalize(to).map(|c| c as f32))
        })
        .collect();
    let off_surface = |method| {
        let hits = run(modules, &scene, method, ProbeKind::Hit, &rays);
        let off: Vec<f64> = hits
            .iter()
            .filter(|h| h.object >= 0)
            .map(|h| {
                let d = [0, 1, 2].map(|k| f64::from(h.p[k]) - f64::from(center[k]));
                ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - 1.0).abs()
            })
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
    let features = Features::from_modules(stage.modules);
    for depth in 2..=8 {
        let options = RenderOptions {
            width: 16,
            height: 16,
            max_depth: depth,
            threshold: 0.0,
            ..RenderOptions::default()
        };
        let entries = raystages::generated::stack_size(t.features(), t.scene(), options.max_depth) as usize;
        assert_eq!(entries, depth as usize - 1, "(D - 1)(B - 1) with B = 2");
        let counts = t
            .render(gpu(), &options)
            .and_then(|_| t.read_ray_counts(gpu()))
            .expect("renders");
        let rays = |stack_entries| {
            let o = reference::Options {
                stack_entries: Some(stack_entries),
                ..reference::Options::from(&options)
            };
            reference::render::<f64>(features, &scene, &[], &o)
                .hits
                .iter()
                .map(|h| h.rays)
                .collect::<Vec<u32>>()
        };
        let unbounded = rays(16 * entries);
        println!(
            "depth {depth}: a stack of {entries}, {} rays in a pixel",
            unbounded.iter().max().unwrap_or(&0)
        );
        assert_eq!(rays(entries), unbounded, "depth {depth}: the CPU's bound dropped a ray");
        assert_eq!(counts, unbounded, "depth {depth}: the GPU's stack dropped a ray");
        assert_ne!(rays(entries - 1), unbounded, "depth {depth}: a smaller stack would do");
        // Every ray of the chain and each one that waits: 2 (D - 1) + 1 in every pixel.
        assert!(
            unbounded.iter().all(|&n| n == 2 * depth - 1),
            "depth {depth}: {unbounded:?}"
        );
    }
}

/// The f32 reference is the shaders' arithmetic, robust sphere roots included: where the
/// lecture's formula is already broken (a sphere 1e4 radii away), the reference's f32 path and
/// the GPU agree ray for ray on hit or miss, and on t to a few ulps. (The f64 reference cannot
/// tell the two formulas apart, so a wrong robust path there would pass every other test.)
#[test]
fn the_f32_reference_has_the_shaders_robust_roots() {
    let modules = stages::stage4::STAGE.modules;
    let features = Features::from_modules(modules);
    for distance in [1e4f32, 1e5] {
        let mut scene = Scene::lecture();
        let m = scene.material(Material::lecture(Vec3::ONE));
        scene.sphere(vec3(0.0, 0.0, -distance), 1.0, m);
        let mut rng = raystages::rng::SplitMix64(11);
        let rays: Vec<ProbeRay> = (0..2000)
            .map(|_| {
                let (a, rho) = (rng.next_f64() * std::f64::consts::TAU, 1.2 * rng.next_f64().sqrt());
                let d = normalize([rho * a.cos(), rho * a.sin(), -f64::from(distance)]);
                ProbeRay::new([0.0; 3], d.map(|c| c as f32))
            })
            .collect();
        let hits = run(modules, &scene, Method::Robust, ProbeKind::Hit, &rays);
        let (mut disagree, mut worst) = (0, 0.0f64);
        let mut lecture_wrong = 0;
        for (r, h) in rays.iter().zip(&hits) {
            let dir = [r.dir[0], r.dir[1], r.dir[2]].map(f64::from);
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

/// The whole of stage 4 moved `--far` D scene sizes off the axes, or scaled: how many of its
/// 512 x 512 pixels differ by more than 2/255 from the same stage at one scene size (at home, for
/// the scale), by each method. Measured on lavapipe (llvmpipe GL within 4):
/// - far: the lecture's 17, 24 and 35,419 (13.5%) at 1e3, 1e4 and 1e5, where its acne covers the
///   sphere and the box falls in its own shadow; the robust 20, 39 and 460 (0.18%): silhouette
///   and shadow-edge pixels, where f32 places the objects themselves a few hundred-thousandths of
///   their size apart;
/// - scaled by 1e-3: the lecture's 0.01 offset is past the whole scene, and its shadow is lost
///   (11,197 pixels); the robust method's 0.
#[test]
fn far_scene_shares() {
    use raystages::Placement;
    use raystages::placement::moved_pixels;
    let stage = &stages::stage4::STAGE;
    let mut traced = raystages_lab::far::Far::new(gpu(), stage).unwrap_or_else(|e| panic!("{e}"));
    let mut at = |far, scale, method| {
        traced
            .render(gpu(), Placement { far, scale }, method, 512)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    // (far, scale, method, the pixels measured, the range a run may give), against far 1 or home
    let expected = [
        (1e3, 1.0, Method::Lecture, 17, 0..=35),
        (1e4, 1.0, Method::Lecture, 24, 0..=50),
        (1e5, 1.0, Method::Lecture, 35_419, 31_000..=40_000),
        (0.0, 1e-3, Method::Lecture, 11_197, 10_000..=12_500),
        (1e3, 1.0, Method::Robust, 20, 0..=40),
        (1e4, 1.0, Method::Robust, 39, 0..=80),
        (1e5, 1.0, Method::Robust, 460, 250..=700),
        (0.0, 1e-3, Method::Robust, 0, 0..=30),
    ];
    for method in Method::ALL {
        let (one, home) = (at(1.0, 1.0, method), at(0.0, 1.0, method));
        for (far, scale, _, measured, range) in expected.iter().filter(|e| e.2 == method) {
            let from = if *far == 0.0 { &home } else { &one };
            let moved = moved_pixels(from, &at(*far, *scale, method));
            let what = format!("{} at far {far:e}, scale {scale:e}", method.name());
            println!("{what}: {moved} pixels differ");
            assert!(
                range.contains(&moved),
                "{what}: {moved} pixels differ, measured {measured} ({range:?} allowed)"
            );
        }
    }
}
