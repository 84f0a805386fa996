//! Ports box.wgsl: the slab test, its hit point, normal and texture coordinates.

use raystages::scene::T_FAR;

use super::ray::{Bounded, Ray, gamma};
use super::{CpuTracer, Method};
use crate::reference::real::{Real, V3, c, sign};

/// `slab_point`.
pub(super) fn slab_point<T: Real>(
    method: Method,
    r: &Ray<T>,
    (t, axis, inside): (T, u32, bool),
    mins: V3<T>,
    maxs: V3<T>,
) -> Bounded<T> {
    let mut p = r.origin + r.dir * t;
    if method == Method::Lecture {
        return Bounded {
            p,
            err: V3::splat(c(0.0)),
        };
    }
    let mut err = (r.origin.abs() + (r.dir * t).abs()) * gamma::<T>(4.0);
    let far_side = (r.dir.get(axis) > c(0.0)) == inside;
    p.set(axis, if far_side { maxs.get(axis) } else { mins.get(axis) });
    err.set(axis, c(0.0));
    Bounded { p, err }
}

impl<T: Real> CpuTracer<'_, T> {
    /// (t, axis, inside), t -1 for a miss.
    pub(super) fn slab_t(&self, r: &Ray<T>, mins: V3<T>, maxs: V3<T>) -> (T, u32, bool) {
        const MISS: (f64, u32, bool) = (-1.0, 0, false);
        let (t_min, t_max) = match self.method {
            // A zero direction component divides by zero and relies on the result being +-inf.
            Method::Lecture => {
                let t_mins = (mins - r.origin) / r.dir;
                let t_maxs = (maxs - r.origin) / r.dir;
                (t_mins.min(t_maxs), t_mins.max(t_maxs))
            }
            Method::Robust => {
                // Axis by axis; box.wgsl does the same with vector selects (a loop over the axes
                // is slow there), with the same values.
                let mut lo = [c::<T>(0.0); 3];
                let mut hi = [c::<T>(0.0); 3];
                for axis in 0..3 {
                    let (o, d) = (r.origin.get(axis), r.dir.get(axis));
                    let (min, max) = (mins.get(axis), maxs.get(axis));
                    let i = axis as usize;
                    if d.abs() < c(1e-30) {
                        // Parallel to this slab: inside it for every t, or never.
                        if o < min || o > max {
                            return (c(MISS.0), MISS.1, MISS.2);
                        }
                        (lo[i], hi[i]) = (T::of_f32(-T_FAR), T::of_f32(T_FAR));
                    } else {
                        let (a, b) = ((min - o) / d, (max - o) / d);
                        (lo[i], hi[i]) = (a.min(b), a.max(b));
                    }
                }
                (V3::new(lo[0], lo[1], lo[2]), V3::new(hi[0], hi[1], hi[2]))
            }
        };
        let t_near = t_min.x.max(t_min.y).max(t_min.z);
        let t_far = t_max.x.min(t_max.y).min(t_max.z);
        if t_near >= t_far || t_far < c(0.0) {
            return (c(MISS.0), MISS.1, MISS.2);
        }
        let inside = t_near < c(0.0);
        let t = if inside { t_far } else { t_near };
        let slabs = if inside { t_max } else { t_min };
        let axis = if t == slabs.x {
            0
        } else if t == slabs.y {
            1
        } else {
            2
        };
        (t, axis, inside)
    }
}

/// `slab_normal`: the face's normal, against the direction along the slab's axis.
pub(super) fn slab_normal<T: Real>(axis: u32, dir: V3<T>) -> V3<T> {
    let mut n = [c::<T>(0.0); 3];
    n[axis as usize] = -sign(dir.get(axis));
    V3::new(n[0], n[1], n[2])
}

/// `box_uv`: the lecture's per-face texture coordinates, from the box-space point.
pub(super) fn box_uv<T: Real>(p: V3<T>, mins: V3<T>, maxs: V3<T>, axis: u32) -> (T, T) {
    let size = maxs - mins;
    let s = (p - mins) / size.x.max(size.y).max(size.z);
    match axis {
        0 => (s.z, s.y),
        1 => (s.z, s.x),
        _ => (s.y, s.x),
    }
}
