//! Ports plane.wgsl: a bounded, two-sided plane, y = 0 in its own space.

use raystages::scene::OBJECT_PLANE;

use super::ray::{Bounded, Hit, Ray, gamma, to_world};
use super::{CpuTracer, Method};
use crate::reference::real::{Real, V3, c, sign};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn hit_planes(&self, r: &Ray<T>, best: &mut Hit<T>) {
        for (i, pl) in self.planes.iter().enumerate() {
            let o = pl.plane_from_world.mul(r.origin, c(1.0));
            let d = pl.plane_from_world.mul(r.dir, c(0.0));
            let parallel = match self.method {
                Method::Lecture => d.y == c(0.0),
                Method::Robust => d.y.abs() < c(1e-30),
            };
            if parallel {
                continue;
            }
            let t = -o.y / d.y;
            if t <= c(0.0) || t >= best.t {
                continue;
            }
            let q = o + d * t;
            let half = c::<T>(0.5);
            if q.x.abs() > half * pl.width || q.z.abs() > half * pl.depth {
                continue;
            }
            let n_local = V3::new(c(0.0), -sign(d.y), c(0.0));
            let n = pl.plane_from_world.transpose_mul(n_local).normalize();
            let extent = pl.width.max(pl.depth);
            let uv = ((q.x + half * pl.width) / extent, (q.z + half * pl.depth) / extent);
            let p = match self.method {
                Method::Lecture => Bounded {
                    p: r.origin + r.dir * t,
                    err: V3::splat(c(0.0)),
                },
                Method::Robust => {
                    let err = (o.abs() + (d * t).abs()) * gamma::<T>(4.0);
                    let local = Bounded {
                        p: V3::new(q.x, c(0.0), q.z),
                        err: V3::new(err.x, c(0.0), err.z),
                    };
                    to_world(&pl.world_from_plane, &pl.plane_from_world, local)
                }
            };
            *best = Hit {
                t,
                p: p.p,
                err: p.err,
                n,
                uv,
                material: pl.material,
                face: 0,
                object: OBJECT_PLANE + i as i32,
                inside: false,
            };
        }
    }
}
