//! Stage 1: compute basics (the book's Program 16.1).
//!
//! A compute shader adds two arrays, one element per invocation, and the sum is read back, as
//! the lecture's first example does. `--len N` adds two seeded random arrays of N elements and
//! checks every sum against the CPU; millions of elements need many workgroups, a 2D grid and a
//! bounds check in the shader.

use raystages::shader::{ADD, Module};

/// The shader, in order: one module.
pub const MODULES: &[Module] = &[ADD];

fn main() {
    raystages::add::run("stage1", MODULES);
}
