//! Ports reflect.wgsl: one mirror ray.

use super::CpuTracer;
use super::ray::{Ray, Tally};
use crate::reference::real::{Real, V3, c, reflect};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn raytrace_reflect(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        if self.material(&h).reflect == c(0.0) {
            return self.shade(&r, &h);
        }
        let dir = reflect(r.dir, h.n);
        let mirror_ray = Ray {
            origin: self.offset_origin(&h, h.n, 0.001),
            dir,
        };
        self.lighting(&r, &h) * self.raytrace_trace(mirror_ray, tally)
    }
}
