//! Stage 4: shadows (the book's Program 16.4).
//!
//! Builds on stage 3: `SHADOW` replaces `UNSHADOWED`. A ray from just off the hit point towards
//! the light finds whether anything is closer than the light; if so, the point gets only the
//! ambient term.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage4",
    title: "shadows",
    program: "16.4",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ALIGNED, WORLD, COLOR, PHONG, SHADOW, TRACE, MAIN,
    ],
    scenes: &[scenes::SPHERE_AND_BOX],
    exercises: &[SHADOW_RAY],
};

const SHADOW_RAY: Exercise = Exercise {
    name: "shadow",
    title: "the shadow ray",
    module: "shadow",
    stub: include_str!("../shaders/exercises/shadow.wgsl"),
    hints: include_str!("../shaders/exercises/shadow.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE]),
};

fn main() {
    raystages::run(&STAGE)
}
