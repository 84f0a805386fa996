//! Stage 5: an oriented box (the book's Program 16.5).
//!
//! Builds on stage 4: `ORIENTED` replaces `ALIGNED`. The ray is moved into the box's own space
//! with `box_from_world`, the same slab test runs there, and the normal comes back with the
//! inverse transpose. Both matrices are made once on the CPU with glam.

use raystages::exercise::{Checked, Exercise, setup};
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
    exercises: &[ORIENTED_BOX],
};

const ORIENTED_BOX: Exercise = Exercise {
    name: "oriented",
    title: "an oriented box",
    module: "oriented",
    stub: include_str!("../shaders/exercises/oriented.wgsl"),
    hints: include_str!("../shaders/exercises/oriented.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE]),
};

fn main() {
    raystages::run(&STAGE)
}
