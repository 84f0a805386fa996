//! Ports sphere.wgsl: the lecture's quadratic and RTG ch. 7's stable roots.

use raystages::scene::OBJECT_SPHERE;

use super::ray::{Hit, Ray, gamma};
use super::scene::Sphere;
use super::{CpuTracer, Method};
use crate::reference::real::{Real, V3, c};

impl<T: Real> CpuTracer<'_, T> {
    /// The closest root in front of the ray, or -1, and whether the ray starts inside.
    fn sphere_t(&self, r: &Ray<T>, s: &Sphere<T>) -> (T, bool) {
        let (t_near, t_far) = match self.method {
            Method::Lecture => {
                let oc = r.origin - s.center;
                let a = r.dir.dot(r.dir);
                let b = c::<T>(2.0) * r.dir.dot(oc);
                let cc = oc.dot(oc) - s.radius * s.radius;
                let disc = b * b - c::<T>(4.0) * a * cc;
                if disc < c(0.0) {
                    return (c(-1.0), false);
                }
                let root = disc.sqrt();
                ((-b - root) / (c::<T>(2.0) * a), (-b + root) / (c::<T>(2.0) * a))
            }
            Method::Robust => {
                // RTG ch. 7: the discriminant from the ray's closest approach (no b^2 - 4ac
                // cancellation), and the two roots without subtracting close numbers.
                let f = r.origin - s.center;
                let b = f.dot(r.dir);
                let cc = f.dot(f) - s.radius * s.radius;
                let g = f - r.dir * b;
                let disc = s.radius * s.radius - g.dot(g);
                if disc < c(0.0) {
                    return (c(-1.0), false);
                }
                let q = -(b + if b >= c(0.0) { disc.sqrt() } else { -disc.sqrt() });
                if q == c(0.0) {
                    return (c(-1.0), false);
                }
                let (t0, t1) = (cc / q, q);
                (t0.min(t1), t0.max(t1))
            }
        };
        if t_far < c(0.0) {
            return (c(-1.0), false);
        }
        let inside = t_near < c(0.0);
        (if inside { t_far } else { t_near }, inside)
    }

    pub(super) fn hit_spheres(&self, r: &Ray<T>, best: &mut Hit<T>) {
        #[allow(clippy::approx_constant, reason = "sphere.wgsl's own PI, digit for digit")]
        const PI: f64 = 3.14159265358979;
        for (i, s) in self.spheres.iter().enumerate() {
            let (t, inside) = self.sphere_t(r, s);
            if t < c(0.0) || t >= best.t {
                continue;
            }
            let mut p = r.origin + r.dir * t;
            let mut n = (p - s.center).normalize();
            let mut err = V3::splat(c(0.0));
            if self.method == Method::Robust {
                // In the sphere's frame, back onto the sphere, as sphere.wgsl does.
                n = ((r.origin - s.center) + r.dir * t).normalize();
                let on_sphere = n * s.radius;
                p = s.center + on_sphere;
                err = on_sphere.abs() * gamma::<T>(6.0) + p.abs() * gamma::<T>(1.0);
            }
            let u = c::<T>(0.5) + (-n.z).atan2(n.x) / (c::<T>(2.0) * c(PI));
            let v = c::<T>(0.5) - (-n.y).asin() / c(PI);
            *best = Hit {
                t,
                p,
                n: if inside { -n } else { n },
                uv: (u, v),
                material: s.material,
                face: 0,
                object: OBJECT_SPHERE + i as i32,
                inside,
                err,
            };
        }
    }
}
