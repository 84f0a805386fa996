//! What a render counted: the rays of the ray tree.

/// How many rays of the ray tree were traced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayStats {
    pub total: u64,
    /// The most in one pixel.
    pub max: u32,
    pub pixels: u64,
}

impl RayStats {
    pub fn mean(&self) -> f64 {
        self.total as f64 / self.pixels.max(1) as f64
    }
}

impl std::fmt::Display for RayStats {
    /// "1.00 rays per pixel (max 1)".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:.2} rays per pixel (max {})", self.mean(), self.max)
    }
}
