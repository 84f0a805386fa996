//! Ports main.wgsl: one pixel, its colour stored as the unorm texture stores it.

use super::CpuTracer;
use super::ray::{Tally, no_hit};
use crate::reference::PixelHit;
use crate::reference::real::{Real, c};

impl<T: Real> CpuTracer<'_, T> {
    /// One pixel: its samples' mean as the unorm store writes it, and the first sample's
    /// primary hit, with the rays of all its samples.
    pub(in crate::reference) fn pixel(&self, px: u32, py: u32, width: u32, height: u32) -> ([u8; 4], PixelHit) {
        let mut tally = Tally {
            rays: 0,
            primary: no_hit(),
        };
        let color = self.pixel_color(px, py, width, height, &mut tally);
        let store = |x: T| (x.max(c(0.0)).min(c(1.0)) * c(255.0) + c(0.5)).floor().to_f64() as u8;
        let h = tally.primary;
        let hit = PixelHit {
            object: h.object,
            t: h.t.to_f64(),
            normal: h.n.to_f64(),
            rays: tally.rays,
        };
        ([store(color.x), store(color.y), store(color.z), 255], hit)
    }
}
