//! Ports phong.wgsl, and the shade of flat.wgsl, lit.wgsl or unlit.wgsl, whichever the
//! composition has.

use super::CpuTracer;
use super::ray::{Hit, Ray};
use crate::reference::real::{Real, V3, c, reflect};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn shade(&self, r: &Ray<T>, h: &Hit<T>) -> V3<T> {
        if self.composition.phong {
            self.lit(r, h) * self.albedo(h)
        } else {
            self.albedo(h)
        }
    }

    /// unlit.wgsl's `lit`, and lit.wgsl's lighting where the composition has no unlit material.
    pub(super) fn lit(&self, r: &Ray<T>, h: &Hit<T>) -> V3<T> {
        if self.composition.unlit && self.material(h).unlit != 0 {
            return V3::splat(c(1.0));
        }
        self.lighting(r, h)
    }

    pub(super) fn lighting(&self, r: &Ray<T>, h: &Hit<T>) -> V3<T> {
        let m = self.material(h);
        let light = &self.light;
        let mut ads = light.global_ambient + light.ambient * m.ambient;
        if self.light_visible(h) {
            let to_light = (light.position - h.p).normalize();
            let mirrored = reflect(-to_light, h.n);
            let cos_theta = to_light.dot(h.n);
            let cos_phi = (-r.dir).dot(mirrored);
            ads = ads + light.diffuse * m.diffuse * cos_theta.max(c(0.0));
            ads = ads + light.specular * m.specular * cos_phi.max(c(0.0)).powf(m.shininess);
        }
        V3::splat(ads)
    }
}
