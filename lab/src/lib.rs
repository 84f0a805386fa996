//! The raystages lab: what the tests, the benchmarks and the charts use to judge the stages, and
//! that no stage binary links.
//!
//! - [`reference`]: the ray stages' shaders ported to Rust, in `f64` (the oracle) or `f32`.
//! - [`probe`]: a stage's own WGSL functions run on rays a test chooses.
//! - [`compare`]: NVIDIA FLIP and the largest channel difference between two images.
//! - [`asset_gen`]: the deterministic generator of the textures in `assets/`.
//! - [`testing`] and [`timing`]: what the workspace's tests and benchmarks share.

pub mod asset_gen;
pub mod compare;
pub mod far;
pub mod probe;
pub mod reference;
pub mod testing;
pub mod timing;

/// The workspace's root, the checkout: where `snapshots/`, `assets/` and `target/` are.
pub fn root() -> &'static std::path::Path {
    std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}
