//! Stage 1: compute basics (the book's Program 16.1).
//!
//! A compute shader adds two arrays, one element per invocation, and the sum is read back, as
//! the lecture's first example does. `--len N` adds two seeded random arrays of N elements and
//! checks every sum against the CPU; millions of elements need many workgroups, a 2D grid and a
//! bounds check in the shader.

use raystages::exercise::{Checked, Exercise, Sums};
use raystages::shader::{ADD, Module};

/// The shader, in order: one module.
pub const MODULES: &[Module] = &[ADD];

/// What the learner writes: the sum, then the index on a grid of workgroups.
pub const EXERCISES: &[Exercise] = &[
    Exercise {
        name: "add",
        title: "the sum, one element per invocation",
        module: "add",
        stub: include_str!("../shaders/exercises/add.wgsl"),
        hints: include_str!("../shaders/exercises/add.hints"),
        checked: Checked::Sums(&[
            Sums {
                name: "the lecture's arrays",
                len: None,
            },
            Sums {
                name: "1000 seeded pairs",
                len: Some(1000),
            },
        ]),
    },
    Exercise {
        name: "grid",
        title: "long arrays: the index on a 2D grid of workgroups",
        module: "add",
        stub: include_str!("../shaders/exercises/grid.wgsl"),
        hints: include_str!("../shaders/exercises/grid.hints"),
        checked: Checked::Sums(&[
            Sums {
                name: "the lecture's arrays",
                len: None,
            },
            // Two rows of 65 535 x 64; past 4 259 775 elements, so that a second row started
            // 65 535 elements in (a row counted in workgroups) leaves the last ones unwritten.
            Sums {
                name: "6 000 000 seeded pairs, on two rows of workgroups",
                len: Some(6_000_000),
            },
        ]),
    },
];

fn main() {
    raystages::add::run("stage1", MODULES);
}
