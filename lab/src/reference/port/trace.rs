//! Ports trace.wgsl: one ray per pixel, shaded.

use super::CpuTracer;
use super::ray::{Ray, Tally};
use crate::reference::real::{Real, V3, c};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn raytrace_trace(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        self.shade(&r, &h)
    }
}
