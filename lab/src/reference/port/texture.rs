//! Ports texture.wgsl, and color.wgsl where the composition has no textures.

use raystages::scene;

use super::CpuTracer;
use super::ray::Hit;
use crate::reference::real::{Real, V3, c};

impl<T: Real> CpuTracer<'_, T> {
    pub(super) fn albedo(&self, h: &Hit<T>) -> V3<T> {
        let m = self.material(h);
        if !self.composition.texture {
            return m.color;
        }
        match m.pattern {
            scene::PATTERN_TEXTURE => self.texel(h.uv, m.texture),
            scene::PATTERN_CHECKER => {
                let cell = ((c::<T>(24.0) * h.uv.0).floor(), (c::<T>(24.0) * h.uv.1).floor());
                // WGSL's float % truncates, as Rust's does.
                V3::splat((cell.0 + cell.1) % c(2.0))
            }
            scene::PATTERN_ROOM_FACES => self.texel(h.uv, m.texture + h.face as i32),
            _ => m.color,
        }
    }

    /// `textureSampleLevel` at level 0 with a bilinear, repeating sampler, at (u, 1 - v): v runs
    /// up the image as in GL, while an image's first row is its top.
    fn texel(&self, uv: (T, T), layer: i32) -> V3<T> {
        let image = if self.layers.is_empty() {
            &self.white
        } else {
            &self.layers[layer.clamp(0, self.layers.len() as i32 - 1) as usize]
        };
        let (w, h) = image.dimensions();
        // Texel centres sit at half-integers; the two neighbours wrap around the edges.
        let axis = |s: T, size: u32| {
            let x = s * c(f64::from(size)) - c(0.5);
            let x0 = x.floor();
            let i0 = (x0.to_f64() as i64).rem_euclid(i64::from(size));
            (i0 as u32, ((i0 + 1) % i64::from(size)) as u32, x - x0)
        };
        let (x0, x1, fx) = axis(uv.0, w);
        let (y0, y1, fy) = axis(c::<T>(1.0) - uv.1, h);
        // Rgba8Unorm reads a byte b as b / 255.
        let at = |x: u32, y: u32| {
            let p = image.get_pixel(x, y).0;
            let unorm = |b: u8| c::<T>(f64::from(b)) / c(255.0);
            V3::new(unorm(p[0]), unorm(p[1]), unorm(p[2]))
        };
        let lerp = |a: V3<T>, b: V3<T>, f: T| a + (b - a) * f;
        lerp(lerp(at(x0, y0), at(x1, y0), fx), lerp(at(x0, y1), at(x1, y1), fx), fy)
    }
}
