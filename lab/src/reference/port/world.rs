//! Ports world.wgsl, and world_room.wgsl where the composition has the room.

use super::CpuTracer;
use super::ray::{Hit, Ray, no_hit};
use crate::reference::real::Real;

impl<T: Real> CpuTracer<'_, T> {
    pub(in crate::reference) fn closest_hit(&self, r: &Ray<T>) -> Hit<T> {
        let mut best = no_hit();
        self.hit_spheres(r, &mut best);
        self.hit_boxes(r, &mut best);
        if self.composition.room {
            self.hit_planes(r, &mut best);
            self.hit_room(r, &mut best);
        }
        best
    }
}
