//! What the test binaries share: the lab's helpers (`raystages_lab::testing`) and the stage list.
#![allow(unused_imports, reason = "each test binary uses a different part of this module")]

pub use raystages::stages::{self, RAY_STAGES};
pub use raystages_lab::testing::*;
