//! Stability where methods fail. Each case runs the stage's own WGSL on the GPU (through a probe
//! or a render), compares it with the f64 reference or with exact geometry, prints its figures,
//! and asserts both that the lecture's method fails where it fails and that the robust one holds.
//! One file per study; the independent f64 oracle, which the far-box and shadow studies judge
//! by, comes first.

mod oracle;

mod far;
mod float;
mod refraction;
mod secondary;
mod shadows;
mod shared;
mod stack;

#[path = "../common/mod.rs"]
mod common;
