//! What the benchmarks share: the lab's helpers (`raystages_lab::timing`) and the stage list.
#![allow(unused_imports, reason = "each benchmark uses a different part of this module")]

pub use raystages::stages::*;
pub use raystages_lab::timing::*;
