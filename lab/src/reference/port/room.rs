//! Ports room.wgsl: the room around everything, seen from inside, and its faces' coordinates.

use raystages::scene::OBJECT_ROOM;

use super::CpuTracer;
use super::r#box::{slab_normal, slab_point};
use super::ray::{Bounded, Hit, Ray};
use crate::reference::real::{Real, c};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn hit_room(&self, r: &Ray<T>, best: &mut Hit<T>) {
        let Some(room) = &self.room else {
            return;
        };
        let slab = self.slab_t(r, room.mins, room.maxs);
        let (t, axis, inside) = slab;
        if t < c(0.0) || !inside || t >= best.t {
            return;
        }
        let Bounded { p, err } = slab_point(self.method, r, slab, room.mins, room.maxs);
        let n = slab_normal(axis, r.dir);
        let face = 2 * axis + u32::from(n.get(axis) < c(0.0));
        let q = (p - room.mins) / (room.maxs - room.mins);
        let one = c::<T>(1.0);
        let uv = match face {
            0 => (q.z, q.y),
            1 => (one - q.z, q.y),
            2 => (q.x, q.z),
            3 => (q.x, one - q.z),
            4 => (one - q.x, q.y),
            _ => (q.x, q.y),
        };
        let half = c::<T>(0.5) / c(f64::from(raystages::assets::LAYER_SIZE));
        let uv = (uv.0.max(half).min(one - half), uv.1.max(half).min(one - half));
        *best = Hit {
            t,
            p,
            n,
            uv,
            material: room.material,
            face,
            object: OBJECT_ROOM,
            inside: true,
            err,
        };
    }
}
