//! Stage 5: an oriented box (the book's Program 16.5).
//!
//! Builds on stage 4: `ORIENTED` replaces `ALIGNED`. The ray is moved into the box's own space
//! with `box_from_world`, the same slab test runs there, and the normal comes back with the
//! inverse transpose. Both matrices are made once on the CPU with glam.

use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage5",
    title: "an oriented (rotated) box",
    program: "16.5",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, WORLD, COLOR, PHONG, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a red sphere and a rotated green box",
        build: scenes::program_16_5,
        depth: 1,
    }],
};

fn main() {
    raystages::run(&STAGE)
}
