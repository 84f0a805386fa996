//! Stability where methods fail. Each case runs the stage's own WGSL on the GPU (through a probe
//! or a render), compares it with the f64 reference or with exact geometry, prints its figures,
//! and asserts both that the lecture's method fails where it fails and that the robust one holds.

mod common;

use common::{gpu, stages};
use glam::{Vec3, vec3};
use raystages::{Material, Method, RenderOptions, Scene, Tracer};
use raystages_lab::probe::{
    Layout, ProbeHit, ProbeKind, ProbeRay, SweepPoint, far_sphere_sweep, float_behaviour, probe,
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
/// the ray itself. On the axis, from the world origin, the robust form is right to 1e6; off the
/// axes, and away from the origin, `o - c` and the direction are rounded too, and it breaks later
/// than the lecture's by a factor of 1000, not never.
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
            "{:>9} {:>22} {:>22}",
            "D/r", "lecture: wrong, t err", "robust: wrong, t err"
        );
        for (l, r) in lecture.iter().zip(&robust) {
            println!(
                "{:>9.0e}   {:>8.3}%, {:>9.2e}   {:>8.3}%, {:>9.2e}",
                l.distance,
                100.0 * l.wrong,
                l.t_error,
                100.0 * r.wrong,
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
            lb <= 3e3,
            "{}: the lecture's discriminant breaks by D/r = 3e3 (got {lb})",
            layout.name()
        );
        for (l, r) in lecture.iter().zip(&robust) {
            // The robust form is never worse than the lecture's, and exact until 1e4.
            assert!(
                r.wrong <= l.wrong,
                "{} at {:e}: robust worse",
                layout.name(),
                r.distance
            );
            if r.distance <= 1e4 {
                assert_eq!(r.wrong, 0.0, "{} at {:e}: robust wrong", layout.name(), r.distance);
                assert!(
                    r.t_error < 1e-6,
                    "{} at {:e}: t error {}",
                    layout.name(),
                    r.distance,
                    r.t_error
                );
            }
        }
        match layout {
            Layout::OnAxis => assert!(rb.is_none(), "on the axis the robust form holds to 1e6 ({rb:?})"),
            _ => assert!(
                rb.is_none_or(|d| d >= 1000.0 * lb),
                "{}: the robust form breaks 1000 times later than the lecture's at least ({rb:?} against {lb})",
                layout.name()
            ),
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

/// The acne study's oracle, which shares no code with the shaders or the reference tracer: the
/// exact closest hit of a ray on the scene's spheres and axis-aligned boxes, in f64, for the f32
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
        let (lo, hi) = (b.mins.as_dvec3().to_array(), b.maxs.as_dvec3().to_array());
        // Each face plane in turn: where the ray crosses it, inside the face's rectangle.
        for axis in 0..3 {
            if d[axis] == 0.0 {
                continue;
            }
            for (plane, outward) in [(lo[axis], -1.0), (hi[axis], 1.0)] {
                let t = (plane - o[axis]) / d[axis];
                let mut p = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
                p[axis] = plane;
                if (0..3).all(|k| k == axis || (lo[k]..=hi[k]).contains(&p[k])) {
                    let mut n = [0.0; 3];
                    n[axis] = outward;
                    keep(t, p, n, raystages::scene::OBJECT_BOX + i as i32);
                }
            }
        }
    }
    best
}

/// Whether the light reaches `p` (on a surface with outward normal `n`), by the oracle, or None
/// where the answer changes when the light moves by 1e-4 of its distance: a shadow ray that
/// grazes an edge, which f32 inputs cannot settle either way.
fn oracle_lit(scene: &Scene, p: [f64; 3], n: [f64; 3]) -> Option<bool> {
    let light = scene.light.position.as_dvec3().to_array();
    let dist = ((0..3).map(|k| (light[k] - p[k]).powi(2)).sum::<f64>()).sqrt();
    let nudge = 1e-4 * dist;
    let mut answers = [[0.0; 3]; 7].into_iter().enumerate().map(|(i, mut by)| {
        if i > 0 {
            by[(i - 1) / 2] = if i % 2 == 0 { nudge } else { -nudge };
        }
        lit_from(scene, p, n, [light[0] + by[0], light[1] + by[1], light[2] + by[2]])
    });
    let first = answers.next()?;
    answers.all(|a| a == first).then_some(first)
}

/// A ray from a negligible step off the surface at `p`, towards `light`, meets nothing nearer.
fn lit_from(scene: &Scene, p: [f64; 3], n: [f64; 3], light: [f64; 3]) -> bool {
    let to_light = [light[0] - p[0], light[1] - p[1], light[2] - p[2]];
    let dist = (to_light.iter().map(|c| c * c).sum::<f64>()).sqrt();
    let facing = n[0] * to_light[0] + n[1] * to_light[1] + n[2] * to_light[2];
    if facing <= 0.0 {
        // The light is behind the surface: the surface itself shadows the point.
        return false;
    }
    let step = 1e-9 * dist.max(p.iter().fold(0.0f64, |m, c| m.max(c.abs())));
    let start = [p[0] + step * n[0], p[1] + step * n[1], p[2] + step * n[2]];
    oracle_hit(scene, start, to_light).is_none_or(|(t, ..)| t >= dist - step)
}

/// Shadow rays, both ways, against the independent oracle above: acne (a lit point shown in
/// shadow, the shadow ray hitting the surface it leaves) and lost shadows (a shadowed point shown
/// lit, the shadow ray starting past what shadows it), in stage 4's scene scaled from 1e-4 to
/// 1e7. Points where the GPU and the oracle see different objects (silhouettes), and points on a
/// box's edge or whose shadow ray grazes one (which f32 inputs cannot settle), are left out and
/// counted. The lecture's fixed step of 0.01 is too short far from the origin and too long at
/// small scales; the robust step of 256 ulps, a fixed 1/65536 near the origin, fails at small
/// scales too, which the error-bound offsets of issue 11 are to mend.
#[test]
fn shadow_acne() {
    let modules = stages::stage4::STAGE.modules;
    println!(
        "{:>11} {:>7} {:>6} {:>8} {:>22} {:>22}",
        "layout", "scale", "lit", "shadowed", "lecture: acne, lost", "robust: acne, lost"
    );
    let study = |layout: ShadowLayout, scale: f32| {
        // The whole scene moved: not at all, a hundred times its size off the axes, or so that
        // the box's top face lies in the plane y = 0.
        let shift = match layout {
            ShadowLayout::AsIs => Vec3::ZERO,
            ShadowLayout::Moved => vec3(370.0, -130.0, 210.0),
            ShadowLayout::TopAtZero => vec3(0.0, -1.0, 0.0),
        } * scale;
        let mut scene = raystages::scenes::program_16_2();
        scene.camera.world_from_camera = glam::Mat4::from_translation(vec3(0.0, 0.0, 5.0 * scale) + shift);
        scene.light.position = scene.light.position * scale + shift;
        for s in &mut scene.spheres {
            s.center = s.center * scale + shift;
            s.radius *= scale;
        }
        for b in &mut scene.boxes {
            b.mins = b.mins * scale + shift;
            b.maxs = b.maxs * scale + shift;
        }
        let n = 96;
        let rays: Vec<ProbeRay> = (0..n * n)
            .map(|i| {
                let (o, d) = reference::primary_ray(&scene, i % n, i / n, n, n);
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
                // On a box's edge the point belongs to two faces, lit and unlit alike.
                let on_edge = scene.boxes.iter().any(|b| {
                    let (lo, hi) = (b.mins.as_dvec3().to_array(), b.maxs.as_dvec3().to_array());
                    let near = |a: f64, b: f64| (a - b).abs() <= 1e-6 * f64::from(scale);
                    (0..3).filter(|&k| near(p[k], lo[k]) || near(p[k], hi[k])).count() >= 2
                });
                Some((id, if on_edge { None } else { oracle_lit(&scene, p, n) }))
            })
            .collect();
        let lit = truth.iter().flatten().filter(|t| t.1 == Some(true)).count();
        let shadowed = truth.iter().flatten().filter(|t| t.1 == Some(false)).count();
        let unsettled = truth.iter().flatten().filter(|t| t.1.is_none()).count();
        let errors = |method| {
            let hits = run(modules, &scene, method, ProbeKind::Shadow, &rays);
            let (mut acne, mut lost, mut other) = (0, 0, 0);
            for (h, t) in hits.iter().zip(&truth) {
                match t {
                    Some((id, _)) if *id != h.object => other += 1,
                    None if h.object >= 0 => other += 1,
                    Some((_, Some(true))) if h.lit == 0 => acne += 1,
                    Some((_, Some(false))) if h.lit == 1 => lost += 1,
                    _ => {}
                }
            }
            (
                acne as f64 / lit.max(1) as f64,
                lost as f64 / shadowed.max(1) as f64,
                other,
            )
        };
        let ((la, ll, lo), (ra, rl, ro)) = (errors(Method::Lecture), errors(Method::Robust));
        println!(
            "{:>11} {scale:>7.0e} {lit:>6} {shadowed:>8} {:>10.2}%, {:>8.2}% {:>10.2}%, {:>8.2}%   (on an edge or grazing: {unsettled}; other object: {lo}, {ro})",
            layout.name(),
            100.0 * la,
            100.0 * ll,
            100.0 * ra,
            100.0 * rl
        );
        assert!(
            lit > 1000 && shadowed > 300,
            "both kinds of point are there ({lit}, {shadowed})"
        );
        assert!(
            lo < 150 && ro < 150,
            "the GPU and the oracle see the same objects ({lo}, {ro})"
        );
        ((la, ll), (ra, rl))
    };
    let mut rows = Vec::new();
    for layout in [ShadowLayout::AsIs, ShadowLayout::Moved, ShadowLayout::TopAtZero] {
        for scale in [1e-4, 1e-3, 1.0, 1e3, 1e5, 1e7] {
            let (l, r) = study(layout, scale);
            rows.push((layout, scale, l, r));
        }
    }
    for &(layout, scale, (la, ll), (ra, rl)) in &rows {
        let expect = SHADOW_FIGURES
            .iter()
            .find(|f| f.0 == layout && f.1 == scale)
            .expect("a figure for every layout and scale");
        let (_, _, lecture, robust) = *expect;
        for (what, got, want) in [
            ("lecture acne", la, lecture.0),
            ("lecture lost", ll, lecture.1),
            ("robust acne", ra, robust.0),
            ("robust lost", rl, robust.1),
        ] {
            // Each share within a fifth of what was measured, and a quarter of a percentage
            // point (3 of the 1345 lit points, 1 of the 556 shadowed ones).
            assert!(
                (got - want).abs() <= 0.0025 + 0.2 * want,
                "{} at scale {scale:e}: {what} is {:.2}%, measured {:.2}%",
                layout.name(),
                100.0 * got,
                100.0 * want
            );
        }
    }
}

/// The shares of lit points shown in shadow (acne) and of shadowed points shown lit (lost).
type Shares = (f64, f64);

/// Where `shadow_acne` puts stage 4's scene.
#[derive(Clone, Copy, Debug, PartialEq)]
enum ShadowLayout {
    /// As the lecture has it, scaled about the world origin.
    AsIs,
    /// Moved off the axes by a hundred times its size.
    Moved,
    /// Moved down so that the box's top face is the plane y = 0.
    TopAtZero,
}

impl ShadowLayout {
    fn name(self) -> &'static str {
        match self {
            ShadowLayout::AsIs => "as is",
            ShadowLayout::Moved => "moved",
            ShadowLayout::TopAtZero => "top at y=0",
        }
    }
}

/// What `shadow_acne` measured on lavapipe: (scale, (lecture acne, lost), (robust acne, lost)).
/// The lecture's 0.01 loses every shadow at 1e-4 and 1e-3 and puts lit points in shadow from 1e5
/// on (from 1e3 when the scene is moved). The robust step loses shadows at small scales (its
/// fixed 1/65536 near the origin is long there), one point of 556 at every scale from 1 on, and
/// more when the scene is moved away from the origin, where 256 ulps of |p| are long: the
/// error-bound offsets are to bring every cell to 0.
const SHADOW_FIGURES: [(ShadowLayout, f32, Shares, Shares); 18] = [
    (ShadowLayout::AsIs, 1e-4, (0.0, 1.0), (0.0, 0.0432)),
    (ShadowLayout::AsIs, 1e-3, (0.0, 1.0), (0.0, 0.018)),
    (ShadowLayout::AsIs, 1.0, (0.0, 0.0162), (0.0, 0.0018)),
    (ShadowLayout::AsIs, 1e3, (0.0, 0.0018), (0.0, 0.0018)),
    (ShadowLayout::AsIs, 1e5, (0.1294, 0.0), (0.0, 0.0018)),
    (ShadowLayout::AsIs, 1e7, (0.8647, 0.0), (0.0, 0.0018)),
    (ShadowLayout::Moved, 1e-4, (0.0, 1.0), (0.0007, 0.1111)),
    (ShadowLayout::Moved, 1e-3, (0.0, 1.0), (0.0, 0.0196)),
    (ShadowLayout::Moved, 1.0, (0.0, 0.0162), (0.0, 0.0144)),
    (ShadowLayout::Moved, 1e3, (0.0126, 0.0), (0.0, 0.0126)),
    (ShadowLayout::Moved, 1e5, (0.916, 0.0), (0.0, 0.0144)),
    (ShadowLayout::Moved, 1e7, (0.8657, 0.0), (0.0, 0.0178)),
    (ShadowLayout::TopAtZero, 1e-4, (0.0, 1.0), (0.0, 0.0432)),
    (ShadowLayout::TopAtZero, 1e-3, (0.0, 1.0), (0.0, 0.018)),
    (ShadowLayout::TopAtZero, 1.0, (0.0, 0.0162), (0.0, 0.0018)),
    (ShadowLayout::TopAtZero, 1e3, (0.0, 0.0018), (0.0, 0.0018)),
    (ShadowLayout::TopAtZero, 1e5, (0.1271, 0.0), (0.0, 0.0018)),
    (ShadowLayout::TopAtZero, 1e7, (0.8647, 0.0), (0.0, 0.0018)),
];

/// Grazing rays at a sphere's silhouette and along a rotated box's edges: no NaN anywhere, no
/// holes at the silhouette (a miss where the exact answer is a clear hit), and at the edges the
/// same misses with either method.
#[test]
fn grazing_rays() {
    // Rays aimed exactly at the box's edges that f64 hits and f32 misses, on lavapipe, with
    // either method.
    const EDGE_HOLES: usize = 207;
    let modules = stages::stage5::STAGE.modules;
    let scene = raystages::scenes::program_16_5();
    let features = Features::from_modules(modules);
    let mut rng = raystages::rng::SplitMix64(7);
    let sphere = scene.spheres[0];
    let c = sphere.center.as_dvec3();
    let eye = glam::DVec3::new(0.0, 0.0, 5.0);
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
        let world = b.world_from_box.transform_point3(Vec3::from(p));
        let dir = (world - eye.as_vec3()).normalize();
        rays.push(ProbeRay::new(eye.as_vec3().to_array(), dir.to_array()));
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
            "{:8}: NaN {nan}, silhouette holes {silhouette} of 2000, edge holes {edges} of 2000 ({edge_hits} edge rays hit)",
            method.name()
        );
        assert_eq!(nan, 0, "{}: no NaN at grazing hits", method.name());
        // Silhouette holes measured 0 on lavapipe, which is deterministic; 1% elsewhere. The edge
        // rays are aimed exactly at an edge, where entering and leaving coincide: hit or miss is
        // decided by the last bit in f32 as in f64, and on lavapipe both methods miss the same
        // 207 of 2000 that f64 hits.
        let allowed = if gpu().is_reference() { 0 } else { 2000 / 100 };
        assert!(
            silhouette <= allowed,
            "{}: at most {allowed} holes at the silhouette, got {silhouette}",
            method.name()
        );
        if gpu().is_reference() {
            assert!(
                edges.abs_diff(EDGE_HOLES) <= EDGE_HOLES / 20,
                "{}: {edges} edge holes, measured {EDGE_HOLES}",
                method.name()
            );
        }
    }
}

/// The FLIP mean allowed between stage 9's render of the TIR cube and the f64 reference's:
/// twice the largest that lavapipe gave, 0.0051 with the robust methods (`cargo test --test
/// stability refraction -- --nocapture`).
const TIR_CUBE_FLIP: f32 = 0.0102;

/// Refraction's hard cases, in the stage's own `bend` and intersection code: a ray that starts
/// inside the sphere finds the far side with the normal facing it; entering and leaving use
/// reciprocal ratios; past the critical angle `refract` returns zero and `bend` mirrors instead.
#[test]
fn refraction_cases() {
    // Inside the sphere: both methods take the far root and flip the normal.
    let modules = stages::stage9::STAGE.modules;
    let mut scene = Scene::lecture();
    let glass = scene.material(Material::lecture(Vec3::ONE).weights(0.0, 0.0, 2.0).ior_ratio(0.66667));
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
        let mut t = common::tracer(&stages::stage9::STAGE, "lecture");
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
        ..Material::lecture(Vec3::ONE).weights(0.0, 0.0, 1.0).ior_ratio(0.66667)
    });
    let wall = scene.material(Material::lecture(vec3(0.25, 1.0, 1.0)));
    scene.oriented_box(
        Vec3::splat(-1.0),
        Vec3::ONE,
        vec3(0.0, 0.0, 1.0),
        vec3(0.0, 45.0, 0.0),
        clear,
    );
    scene.room(20.0, wall);
    // Stage 9's own `bend` meets the same edge: past the critical angle it must mirror the ray,
    // as the f64 reference does, not pass it straight on or hand back a zero direction.
    let stage9 = &stages::stage9::STAGE;
    let mut t9 = Tracer::new(gpu(), stage9.modules, scene.clone(), &[]).expect("a tracer");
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
    let mut t = Tracer::new(gpu(), stages::stage10::STAGE.modules, scene, &[]).expect("a tracer");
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
    let mut t: Tracer = common::tracer(&stages::stage10::STAGE, "mirrors");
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
        let entries = t.stack_size(&options);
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
        f.bit_steps,
        "the robust ray offsets step floats through their bit patterns"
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
    let glass = scene.material(Material::lecture(Vec3::ONE).weights(0.0, 0.5, 0.5).ior_ratio(0.66667));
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
        let entries = t.stack_size(&options) as usize;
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
