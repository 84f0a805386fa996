//! Ports stack.wgsl: the weighted walk of the whole ray tree.

use super::CpuTracer;
use super::ray::{Ray, Tally};
use crate::reference::real::{Real, V3, c, reflect, refract};

impl<T: Real> CpuTracer<'_, T> {
    /// The weighted walk of the whole ray tree, depth first: see `stack.wgsl`. The ray being
    /// traced is `e`; only a refracted sibling left for later waits in `stack`.
    pub(super) fn raytrace_stack(&self, primary: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        struct Pending<T> {
            ray: Ray<T>,
            weight: V3<T>,
            depth: u32,
        }
        let mut stack = Vec::with_capacity(self.stack_size);
        let mut e = Pending {
            ray: primary,
            weight: V3::splat(c(1.0)),
            depth: 1,
        };
        let mut color = V3::splat(c(0.0));
        loop {
            let mut next = None;
            let h = self.trace(&e.ray, tally);
            if h.object >= 0 {
                let m = self.material(&h);
                let w = e.weight * self.lit(&e.ray, &h);
                if m.base != c(0.0) {
                    color = color + w * m.base * self.albedo(&h);
                }
                if e.depth < self.max_depth {
                    let mut reflect_weight = w * m.reflect;
                    let mut refracted = None;
                    if m.refract != c(0.0) {
                        let ratio = if h.inside {
                            c::<T>(1.0) / m.ior_ratio
                        } else {
                            m.ior_ratio
                        };
                        let t = refract(e.ray.dir, h.n, ratio);
                        if t.dot(t) == c(0.0) {
                            // Total internal reflection: the refracted share goes to the mirror ray.
                            reflect_weight = reflect_weight + w * m.refract;
                        } else if self.worth_tracing(w * m.refract) {
                            refracted = Some(Pending {
                                ray: Ray {
                                    origin: self.offset_origin(&h, -h.n, 0.001),
                                    dir: t.normalize(),
                                },
                                weight: w * m.refract,
                                depth: e.depth + 1,
                            });
                        }
                    }
                    // The mirror ray is traced next and the refracted one waits, if there are both.
                    if self.worth_tracing(reflect_weight) {
                        next = Some(Pending {
                            ray: Ray {
                                origin: self.offset_origin(&h, h.n, 0.001),
                                dir: reflect(e.ray.dir, h.n),
                            },
                            weight: reflect_weight,
                            depth: e.depth + 1,
                        });
                        if let Some(r) = refracted
                            && stack.len() < self.stack_size
                        {
                            stack.push(r);
                        }
                    } else {
                        next = refracted;
                    }
                }
            }
            match next.or_else(|| stack.pop()) {
                Some(n) => e = n,
                None => break,
            }
        }
        color
    }

    fn worth_tracing(&self, weight: V3<T>) -> bool {
        weight.x.max(weight.y).max(weight.z) > self.threshold
    }
}
