//! The independent f64 oracle: exact hits and exact shadows on the scene's spheres and boxes,
//! written apart from the shaders and the reference tracer so that neither can agree with it by
//! sharing a mistake.

use crate::shared::normalize;
use raystages::Scene;
use raystages_lab::probe::f32_ulp;

/// The shadow and far-box studies' oracle, which shares no code with the shaders or the
/// reference tracer: the exact closest hit of a ray on the scene's spheres and boxes (aligned or
/// oriented), in f64, for the f32
/// ray the GPU traces with its direction renormalised, and the hit point put back on the
/// surface. It returns (t, the point, the unit outward normal, the object as `ray.wgsl` numbers
/// it).
pub fn oracle_hit(scene: &Scene, o: [f64; 3], d: [f64; 3]) -> Option<(f64, [f64; 3], [f64; 3], i32)> {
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
pub fn oracle_lit(scene: &Scene, p: [f64; 3], n: [f64; 3]) -> Option<bool> {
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

/// The exact (f64) distance of `p` from the surface of object `id`, as the GPU has it in f32.
pub fn surface_distance(scene: &Scene, id: i32, p: [f64; 3]) -> f64 {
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
