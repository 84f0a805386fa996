//! Ports ray.wgsl: rays, hits, the robust error bounds, `trace` and `offset_origin`.

use raystages::scene::T_FAR;

use super::{CpuTracer, Method};
use crate::reference::real::{M4, Real, V3, c, sign};

#[derive(Clone, Copy, Debug)]
pub(in crate::reference) struct Ray<T> {
    pub(in crate::reference) origin: V3<T>,
    pub(in crate::reference) dir: V3<T>,
}

#[derive(Clone, Copy, Debug)]
pub(in crate::reference) struct Hit<T> {
    pub(in crate::reference) t: T,
    pub(super) p: V3<T>,
    pub(in crate::reference) n: V3<T>,
    pub(super) uv: (T, T),
    pub(super) material: u32,
    pub(super) face: u32,
    pub(in crate::reference) object: i32,
    pub(super) inside: bool,
    /// Robust: a bound on each coordinate's rounding error in `p` (zero for the lecture's).
    pub(super) err: V3<T>,
}

/// A point, and a bound on the rounding error of each of its coordinates.
#[derive(Clone, Copy, Debug)]
pub(super) struct Bounded<T> {
    pub(super) p: V3<T>,
    pub(super) err: V3<T>,
}

/// pbrt's gamma(n): a bound on the relative error of n roundings in a row, in T's precision.
pub(super) fn gamma<T: Real>(n: f64) -> T {
    let e = n * T::EPSILON / 2.0;
    c(e / (1.0 - e))
}

/// The same bound for the scene's own data, which is f32 whatever T is.
fn data_gamma<T: Real>(n: f64) -> T {
    c(f64::from(gamma::<f32>(n)))
}

/// `to_world` in ray.wgsl: a point in an object's space moved to the world, with its bound.
pub(super) fn to_world<T: Real>(world_from: &M4<T>, from_world: &M4<T>, local: Bounded<T>) -> Bounded<T> {
    let p = world_from.mul(local.p, c(1.0));
    let own = world_from.abs_mul(local.p.abs()) + world_from.abs_translation();
    let back = world_from.abs_mul(from_world.abs_mul(p.abs()) + from_world.abs_translation());
    Bounded {
        p,
        err: world_from.abs_mul(local.err) * (c::<T>(1.0) + gamma::<T>(3.0))
            + (own + back) * gamma::<T>(4.0)
            + own * data_gamma::<T>(8.0),
    }
}

pub(super) fn no_hit<T: Real>() -> Hit<T> {
    let zero = V3::splat(c(0.0));
    Hit {
        t: T::of_f32(T_FAR),
        p: zero,
        n: zero,
        uv: (c(0.0), c(0.0)),
        material: 0,
        face: 0,
        object: -1,
        inside: false,
        err: zero,
    }
}

/// `rays_traced`, and the primary ray's hit for [`PixelHit`].
pub(super) struct Tally<T> {
    pub(super) rays: u32,
    pub(super) primary: Hit<T>,
}

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn trace(&self, r: &Ray<T>, tally: &mut Tally<T>) -> Hit<T> {
        let h = self.closest_hit(r);
        if tally.rays == 0 {
            tally.primary = h;
        }
        tally.rays += 1;
        h
    }

    /// Where a secondary or shadow ray starts: just off the surface at `h.p`, towards `side`
    /// (the unit normal on the side the new ray leaves from): the lecture's fixed `distance`,
    /// or past the hit point's error bound and one float further, as ray.wgsl does.
    pub(in crate::reference) fn offset_origin(&self, h: &Hit<T>, side: V3<T>, distance: f64) -> V3<T> {
        const MIN_STEP: f64 = 1e-30;
        match self.method {
            Method::Lecture => h.p + side * c::<T>(distance),
            Method::Robust => {
                let moved = h.p + side * side.abs().dot(h.err).max(c(MIN_STEP));
                let ulp = moved.abs() * c::<T>(T::EPSILON);
                moved + V3::new(sign(side.x), sign(side.y), sign(side.z)) * ulp.max(V3::splat(c(MIN_STEP)))
            }
        }
    }
}
