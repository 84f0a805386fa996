//! The independent f64 oracle: exact hits and exact shadows on the scene's spheres and boxes,
//! written apart from the shaders and the reference tracer so that neither can agree with it by
//! sharing a mistake.

use crate::shared::unit;
use glam::DVec3;
use raystages::Scene;
use raystages_lab::probe::f32_ulp;

/// The shadow and far-box studies' oracle, which shares no code with the shaders or the
/// reference tracer: the exact closest hit of a ray on the scene's spheres and boxes (aligned or
/// oriented), in f64, for the f32 ray the GPU traces with its direction renormalised, and the
/// hit point put back on the surface. It returns (t, the point, the unit outward normal, the
/// object as `ray.wgsl` numbers it).
pub fn oracle_hit(scene: &Scene, o: DVec3, d: DVec3) -> Option<(f64, DVec3, DVec3, i32)> {
    let d = unit(d);
    let mut best: Option<(f64, DVec3, DVec3, i32)> = None;
    let mut keep = |t: f64, p: DVec3, n: DVec3, id: i32| {
        if t > 0.0 && best.is_none_or(|b| t < b.0) {
            best = Some((t, p, n, id));
        }
    };
    for (i, s) in scene.spheres.iter().enumerate() {
        let (c, r) = (s.center.as_dvec3(), f64::from(s.radius));
        let oc = o - c;
        let b = oc.dot(d);
        let perp = oc - d * b;
        let disc = r * r - perp.dot(perp);
        if disc < 0.0 {
            continue;
        }
        let q = -(b + disc.sqrt().copysign(b));
        let cc = oc.dot(oc) - r * r;
        for t in [cc / q, q] {
            let n = unit(o + d * t - c);
            keep(t, c + n * r, n, i as i32);
        }
    }
    for (i, b) in scene.boxes.iter().enumerate() {
        // In the box's space, through its f32 box_from_world (the identity for an aligned box)
        // taken exactly in f64: each face plane in turn, where the ray crosses it, inside the
        // face's rectangle.
        let (lo, hi) = (b.mins.as_dvec3(), b.maxs.as_dvec3());
        let m = b.box_from_world.as_dmat4();
        let ol = m.transform_point3(o);
        let dl = m.transform_vector3(d);
        for axis in 0..3 {
            if dl[axis] == 0.0 {
                continue;
            }
            for (plane, outward) in [(lo[axis], -1.0), (hi[axis], 1.0)] {
                let t = (plane - ol[axis]) / dl[axis];
                let mut q = ol + dl * t;
                q[axis] = plane;
                if (0..3).all(|k| k == axis || (lo[k]..=hi[k]).contains(&q[k])) {
                    let mut n = DVec3::ZERO;
                    n[axis] = outward;
                    // Normals go back with the transpose of box_from_world.
                    let n = m.transpose().transform_vector3(n).normalize();
                    keep(t, o + d * t, n, raystages::scene::OBJECT_BOX + i as i32);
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
pub fn oracle_lit(scene: &Scene, p: DVec3, n: DVec3) -> Option<bool> {
    let light = scene.light.position.as_dvec3();
    let nudge = 1e-4 * (light - p).length();
    let lift = 8.0 * f32_ulp(p.abs().max_element());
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
fn lit_from(scene: &Scene, p: DVec3, n: DVec3, light: DVec3, lift: Option<f64>) -> bool {
    let to_light = light - p;
    if lift.is_none() && n.dot(to_light) <= 0.0 {
        return false;
    }
    let step = lift.unwrap_or(1e-9 * to_light.length().max(p.abs().max_element()));
    let start = p + n * step;
    let to_light = light - start;
    oracle_hit(scene, start, to_light).is_none_or(|(t, ..)| t >= to_light.length())
}

/// The exact (f64) distance of `p` from the surface of object `id`, as the GPU has it in f32.
pub fn surface_distance(scene: &Scene, id: i32, p: DVec3) -> f64 {
    if id < raystages::scene::OBJECT_BOX {
        let s = scene.spheres[(id - raystages::scene::OBJECT_SPHERE) as usize];
        return ((p - s.center.as_dvec3()).length() - f64::from(s.radius)).abs();
    }
    let b = scene.boxes[(id - raystages::scene::OBJECT_BOX) as usize];
    let q = b.box_from_world.as_dmat4().transform_point3(p);
    let (lo, hi) = (b.mins.as_dvec3(), b.maxs.as_dvec3());
    // The nearest face plane (box_from_world is rigid, so box-space distances are world ones).
    (q - lo).abs().min((q - hi).abs()).min_element()
}
