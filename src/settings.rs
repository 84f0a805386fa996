//! The render settings that the command line, the GPU tracer and the CPU reference share: what a
//! render is asked for, whichever of them traces it. The knobs that only the GPU has (workgroup
//! shape, ray counting) are the tracer's own ([`crate::tracer::Tuning`]).

/// The numerical methods a render uses: the lecture's, or the robust ones beside them
/// (`ROBUST` in the shaders).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Method {
    /// The lecture's formulas and fixed ray offsets: the course's images.
    #[default]
    Lecture,
    /// The stable ray/sphere roots, the slab test without inf or NaN, and ray offsets scaled to
    /// the hit point.
    Robust,
}

impl Method {
    /// Both, the lecture's first: the order `--method` lists them in.
    pub const ALL: [Method; 2] = [Method::Lecture, Method::Robust];

    /// The shaders' `ROBUST` pipeline constant for this method.
    pub fn constant(self) -> (&'static str, f64) {
        ("ROBUST", f64::from(u8::from(self == Method::Robust)))
    }

    /// The `--method` value.
    pub fn name(self) -> &'static str {
        match self {
            Method::Lecture => "lecture",
            Method::Robust => "robust",
        }
    }

    /// The other one (the window's M key).
    pub fn toggled(self) -> Method {
        match self {
            Method::Lecture => Method::Robust,
            Method::Robust => Method::Lecture,
        }
    }
}

/// What one render is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// The deepest ray of the tree (stage 10; the primary ray is depth 1).
    pub max_depth: u32,
    /// Secondary rays whose weight is at most this are not traced (stage 10).
    pub threshold: f32,
    pub method: Method,
    /// Antialiasing samples per pixel: a square, 1 to [`MAX_SAMPLES`], stratified and seeded.
    pub samples: u32,
}

impl Default for RenderOptions {
    /// The lecture's 512 x 512 image, one ray per pixel, four levels deep.
    fn default() -> Self {
        RenderOptions {
            width: 512,
            height: 512,
            max_depth: 4,
            threshold: DEFAULT_THRESHOLD,
            method: Method::Lecture,
            samples: 1,
        }
    }
}

/// The antialiasing jitter's seed: fixed, so that every render is the same.
pub const SEED: u32 = 0x5eed_2026;

/// The most antialiasing samples per pixel (an 8 x 8 grid).
pub const MAX_SAMPLES: u32 = 64;

/// The largest `--depth`: a ray tree deeper than this is a mistake, not a wish.
pub const MAX_DEPTH: u32 = 64;

/// Half of one 8-bit step: a ray weighted less cannot move a pixel by a full step unless what it
/// sees is brighter than white.
pub const DEFAULT_THRESHOLD: f32 = 0.5 / 255.0;

/// The side of the sample grid for `samples` per pixel (rounded down to a square, at most
/// [`MAX_SAMPLES`]).
pub fn sample_grid(samples: u32) -> u32 {
    samples.clamp(1, MAX_SAMPLES).isqrt()
}
