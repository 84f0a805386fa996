//! Ports refract.wgsl: a glass object's two refractions, in and out.

use super::CpuTracer;
use super::ray::{Ray, Tally};
use crate::reference::real::{Real, V3, c, reflect, refract};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn raytrace_refract(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        let m = self.material(&h);
        if m.refract == c(0.0) {
            return self.shade(&r, &h);
        }
        let dir = bend(r.dir, h.n, m.ior_ratio);
        let in_ray = Ray {
            origin: self.offset_origin(&h, -h.n, 0.001),
            dir,
        };
        let exit = self.trace(&in_ray, tally);
        // The book's second-level miss is white.
        if exit.object < 0 {
            return V3::splat(c(1.0));
        }
        let dir = bend(in_ray.dir, exit.n, c::<T>(1.0) / m.ior_ratio);
        let out_ray = Ray {
            origin: self.offset_origin(&exit, -exit.n, 0.001),
            dir,
        };
        let color = self.raytrace_trace(out_ray, tally);
        // The shader's m.refract x lighting x m.refract x lighting x color, grouped the same way
        // (a scalar times a vector is the same either way round).
        self.lighting(&r, &h) * m.refract * m.refract * self.lighting(&in_ray, &exit) * color
    }
}

/// `bend`: the refracted direction, or the mirrored one under total internal
/// reflection.
fn bend<T: Real>(d: V3<T>, n: V3<T>, ratio: T) -> V3<T> {
    let t = refract(d, n, ratio);
    if t.dot(t) == c(0.0) {
        return reflect(d, n);
    }
    t.normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Past the critical angle (41.8 degrees out of glass of n = 1.5) `refract` gives the zero
    /// vector, and `bend`, as refract.wgsl's, mirrors the ray instead: a finite unit direction
    /// leaving on the side it came from. Below it, the ray is bent, not mirrored.
    #[test]
    fn bend_mirrors_past_the_critical_angle() {
        let n = V3::<f64>::new(0.0, 0.0, 1.0);
        let at = |degrees: f64| {
            let a = degrees.to_radians();
            V3::<f64>::new(a.sin(), 0.0, -a.cos())
        };
        let out_of_glass = 1.0 / f64::from(raystages::scenes::GLASS_IOR_RATIO);
        let past = bend(at(50.0), n, out_of_glass);
        assert_eq!(
            refract(at(50.0), n, out_of_glass).dot(refract(at(50.0), n, out_of_glass)),
            0.0
        );
        assert!((past.length() - 1.0).abs() < 1e-12, "a unit direction: {past:?}");
        let mirrored = reflect(at(50.0), n);
        assert!((past - mirrored).length() < 1e-12, "mirrored: {past:?}");
        assert!(past.z > 0.0, "it leaves on the side it came from");
        let below = bend(at(30.0), n, out_of_glass);
        assert!(
            below.z < 0.0 && (below.length() - 1.0).abs() < 1e-12,
            "bent through: {below:?}"
        );
    }
}
