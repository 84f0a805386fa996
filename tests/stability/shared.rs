//! What the studies share: the probe run that panics with the adapter's error, and small checks.

use crate::common::gpu;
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

pub fn normalize(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}
