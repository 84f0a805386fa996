//! Ports shadow.wgsl, and unshadowed.wgsl where the composition has no shadows.

use super::ray::{Hit, Ray};
use super::{CpuTracer, Method};
use crate::reference::real::{Real, c};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn light_visible(&self, h: &Hit<T>) -> bool {
        if !self.composition.shadow {
            return true;
        }
        let to_light = self.light.position - h.p;
        if self.method == Method::Robust && h.n.dot(to_light) <= c(0.0) {
            return false;
        }
        let dir = to_light.normalize();
        let shadow_ray = Ray {
            origin: self.offset_origin(h, h.n, 0.01),
            dir,
        };
        let blocker = self.closest_hit(&shadow_ray);
        blocker.object < 0 || blocker.t >= to_light.length()
    }
}
