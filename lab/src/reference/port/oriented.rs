//! Ports oriented.wgsl, and aligned.wgsl where the composition's boxes are axis-aligned.

use raystages::scene::OBJECT_BOX;

use super::r#box::{box_uv, slab_normal, slab_point};
use super::ray::{Bounded, Hit, Ray, to_world};
use super::{CpuTracer, Method};
use crate::reference::real::{Real, V3, c};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn hit_boxes(&self, r: &Ray<T>, best: &mut Hit<T>) {
        for (i, b) in self.boxes.iter().enumerate() {
            // Aligned boxes test the world ray; oriented ones move it into box space first
            // (the direction not renormalised, so that t is the same in both spaces).
            let local = if self.composition.oriented {
                Ray {
                    origin: b.box_from_world.mul(r.origin, c(1.0)),
                    dir: b.box_from_world.mul(r.dir, c(0.0)),
                }
            } else {
                *r
            };
            let slab = self.slab_t(&local, b.mins, b.maxs);
            let (t, axis, inside) = slab;
            if t < c(0.0) || t >= best.t {
                continue;
            }
            let p_local = slab_point(self.method, &local, slab, b.mins, b.maxs);
            let (p, n) = if self.composition.oriented {
                let n = b.box_from_world.transpose_mul(slab_normal(axis, local.dir)).normalize();
                let p = match self.method {
                    Method::Lecture => Bounded {
                        p: r.origin + r.dir * t,
                        err: V3::splat(c(0.0)),
                    },
                    Method::Robust => to_world(&b.world_from_box, &b.box_from_world, p_local),
                };
                (p, n)
            } else {
                (p_local, slab_normal(axis, r.dir))
            };
            *best = Hit {
                t,
                p: p.p,
                err: p.err,
                n,
                uv: box_uv(p_local.p, b.mins, b.maxs, axis),
                material: b.material,
                face: axis,
                object: OBJECT_BOX + i as i32,
                inside,
            };
        }
    }
}
