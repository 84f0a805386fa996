//! What the studies share: the probe run that panics with the adapter's error, a probe's vectors
//! in f64, and small checks.

use crate::common::gpu;
use glam::{DVec3, Vec4};
use raystages::{Method, Scene};
use raystages_lab::probe::{ProbeHit, ProbeKind, ProbeRay, probe};

pub fn run(
    modules: &[raystages::shader::Module],
    scene: &Scene,
    method: Method,
    kind: ProbeKind,
    rays: &[ProbeRay],
) -> Vec<ProbeHit> {
    probe(gpu(), modules, scene, method, kind, rays).unwrap_or_else(|e| panic!("{e}"))
}

pub fn finite(h: &ProbeHit) -> bool {
    h.t.is_finite() && h.n.iter().all(|c| c.is_finite())
}

/// The xyz of a probe's f32 vector (a ray's or a hit's), exactly, in f64.
pub fn dvec3(v: [f32; 4]) -> DVec3 {
    Vec4::from(v).truncate().as_dvec3()
}

/// `v` over its length. It divides, as the studies always have: glam's `normalize` multiplies by
/// the reciprocal, which can round the last bit otherwise and move a grazing ray.
pub fn unit(v: DVec3) -> DVec3 {
    v / v.length()
}
