//! The far-sphere sweep: a stage's sphere test against the exact answer, ever further away.

use glam::{DVec3, Vec3};
use raystages::error::Result;
use raystages::gpu::Gpu;
use raystages::scene::Scene;
use raystages::settings::Method;
use raystages::shader::Module;

use super::{ProbeHit, ProbeKind, ProbeRay, probe};

/// One distance of [`far_sphere_sweep`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// Distance of the sphere's centre from the ray origins, in radii.
    pub distance: f64,
    /// Rays whose hit or miss disagrees with the exact answer, a share of all rays.
    pub wrong: f64,
    /// Rays that pass the silhouette by no more than 8 ulps of |o - c| (as f32 has it), which
    /// f32 inputs cannot resolve: a share of all rays.
    pub unresolved: f64,
    /// Wrong rays among the others, which a method must get right: a count.
    pub wrong_resolved: usize,
    /// The median relative error in t over the rays that rightly hit.
    pub t_error: f64,
}

/// Where [`far_sphere_sweep`] puts the rays' origin and the sphere.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Rays from the world origin, the sphere on the -z axis: the easy case, where `o - c` and
    /// most of the direction are exact.
    OnAxis,
    /// Rays from the world origin, the sphere along (0.48, -0.6, -0.64), off every axis.
    OffAxis,
    /// As `OffAxis`, with the rays' origin at (3.7, -1.3, 2.1), away from the world origin.
    Translated,
}

impl Layout {
    pub const ALL: [Layout; 3] = [Layout::OnAxis, Layout::OffAxis, Layout::Translated];

    pub fn name(self) -> &'static str {
        match self {
            Layout::OnAxis => "on the axis",
            Layout::OffAxis => "off the axes",
            Layout::Translated => "off the axes, moved",
        }
    }

    pub fn origin(self) -> [f64; 3] {
        match self {
            Layout::Translated => [3.7, -1.3, 2.1],
            _ => [0.0; 3],
        }
    }

    /// The unit direction from the origin to the sphere's centre.
    pub fn axis(self) -> [f64; 3] {
        match self {
            Layout::OnAxis => [0.0, 0.0, -1.0],
            _ => [0.48, -0.6, -0.64],
        }
    }
}

/// The exact answer for a ray and a sphere, in f64, for f32 inputs: (the ray's signed distance
/// from the silhouette, |oc x d| / |d| - r, which is negative for a hit; the near root in front
/// of the origin, for a hit). The direction is renormalised in f64 and the centre's distance
/// from the ray is taken from the cross product, which does not cancel.
pub fn sphere_truth(o: DVec3, d: DVec3, c: DVec3, r: f64) -> (f64, Option<f64>) {
    let oc = o - c;
    // Divided by the length rather than `normalize`d, which multiplies by its reciprocal.
    let d = d / d.length();
    let perp = oc.cross(d).length();
    let b = oc.dot(d);
    let root = (perp < r && b < 0.0).then(|| -b - ((r - perp) * (r + perp)).sqrt());
    (perp - r, root.filter(|&t| t > 0.0))
}

/// A sphere of radius 1 at each distance from the rays' origin, in `layout`, against `rays`
/// seeded rays aimed at a disc of 1.2 radii around its centre. The truth is [`sphere_truth`],
/// for the very f32 origin, direction and centre the GPU has.
pub fn far_sphere_sweep(
    gpu: &Gpu,
    modules: &[Module],
    distances: &[f64],
    rays: usize,
    method: Method,
    layout: Layout,
) -> Result<Vec<SweepPoint>> {
    let (origin, axis) = (DVec3::from_array(layout.origin()), DVec3::from_array(layout.axis()));
    // Two unit vectors across the axis, for the disc the rays aim at.
    let u = {
        let c = axis.cross(if axis.z.abs() < 0.9 { DVec3::Z } else { DVec3::X });
        c / c.length()
    };
    let v = axis.cross(u);
    let o32 = origin.as_vec3();
    let o = o32.as_dvec3();
    let mut points = Vec::new();
    for &d in distances {
        let c32 = (origin + d * axis).as_vec3();
        let c = c32.as_dvec3();
        let mut scene = Scene::lecture();
        let m = scene.material(raystages::Material::lecture(Vec3::ONE));
        scene.sphere(c32, 1.0, m);
        let mut rng = raystages::rng::SplitMix64(42);
        let mut next = || rng.next_f64();
        let distance = (o - c).length();
        let resolution = 8.0 * f32_ulp(distance);
        let (mut probes, mut truth) = (Vec::new(), Vec::new());
        while probes.len() < rays {
            let (a, rho) = (next() * std::f64::consts::TAU, 1.2 * next().sqrt());
            let aim = c + rho * (a.cos() * u + a.sin() * v) - o;
            let dir32 = (aim / aim.length()).as_vec3();
            let (margin, t) = sphere_truth(o, dir32.as_dvec3(), c, 1.0);
            truth.push((margin.abs() <= resolution, t));
            probes.push(ProbeRay::new(o32.to_array(), dir32.to_array()));
        }
        let hits = probe(gpu, modules, &scene, method, ProbeKind::Hit, &probes)?;
        let wrong = |h: &ProbeHit, t: &Option<f64>| (h.object >= 0) != t.is_some();
        let all_wrong = hits.iter().zip(&truth).filter(|(h, (_, t))| wrong(h, t)).count();
        let wrong_resolved = hits
            .iter()
            .zip(&truth)
            .filter(|(h, (unresolved, t))| !unresolved && wrong(h, t))
            .count();
        let unresolved = truth.iter().filter(|(u, _)| *u).count();
        let mut errors: Vec<f64> = hits
            .iter()
            .zip(&truth)
            .filter_map(|(h, (_, t))| t.filter(|_| h.object >= 0).map(|t| ((f64::from(h.t) - t) / t).abs()))
            .collect();
        errors.sort_by(f64::total_cmp);
        points.push(SweepPoint {
            distance: d,
            wrong: all_wrong as f64 / probes.len() as f64,
            unresolved: unresolved as f64 / probes.len() as f64,
            wrong_resolved,
            t_error: errors.get(errors.len() / 2).copied().unwrap_or(0.0),
        });
    }
    Ok(points)
}

/// The gap between |x|, rounded to f32, and the next f32 up: what f32 inputs cannot resolve.
pub fn f32_ulp(x: f64) -> f64 {
    let x = x.abs() as f32;
    f64::from(f32::from_bits(x.to_bits() + 1) - x)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::sphere_truth;

    /// The oracle against closed forms, far from the origin and off the axes: a ray through the
    /// centre hits at |o - c| - r, and a ray tangent to the sphere passes it at r exactly.
    #[test]
    fn sphere_truth_meets_closed_forms() {
        let o = DVec3::new(3.7, -1.3, 2.1);
        let axis = DVec3::new(0.48, -0.6, -0.64);
        for d in [2.0, 1e3, 1e6] {
            let c = o + d * axis;
            let (margin, t) = sphere_truth(o, 3.0 * axis, c, 1.0);
            assert!((margin + 1.0).abs() < 1e-14 * d, "through the centre at {d}: {margin}");
            let t = t.expect("the ray through the centre hits");
            assert!((t - (d - 1.0)).abs() < 1e-14 * d, "through the centre at {d}: t {t}");
            // Tangent: aimed at the point where the tangent from o touches the sphere.
            let across = DVec3::new(0.8, 0.64, 0.0) / (0.8f64 * 0.8 + 0.64 * 0.64).sqrt();
            let across = across - across.dot(axis) * axis;
            let l = across.length();
            let (cos, sin) = ((d * d - 1.0f64).sqrt() / d, 1.0 / d);
            let dir = cos * axis + sin * across / l;
            let (margin, _) = sphere_truth(o, dir, c, 1.0);
            assert!(margin.abs() < 1e-14 * d, "tangent at {d}: {margin}");
        }
    }
}
