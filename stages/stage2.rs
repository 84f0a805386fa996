//! Stage 2: plain ray casting (the book's Program 16.2).
//!
//! Builds on stage 1's compute dispatch: an invocation casts a ray for each of its pixels (one in
//! the lecture, four here) from the lecture's pinhole camera and writes the colour of the closest hit, a sphere (the quadratic) or an
//! axis-aligned box (the slab test), into a storage texture. The texture is cleared to pink
//! first, so a pixel the shader never wrote shows; a miss is black.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage2",
    title: "plain ray casting of a sphere and a box",
    program: "16.2",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ALIGNED, WORLD, COLOR, FLAT, TRACE, MAIN,
    ],
    scenes: &[scenes::SPHERE_AND_BOX],
    exercises: &[SPHERE_EX],
};

const SPHERE_EX: Exercise = Exercise {
    name: "sphere",
    title: "the ray and the sphere",
    module: "sphere",
    stub: include_str!("../shaders/exercises/sphere.wgsl"),
    hints: include_str!("../shaders/exercises/sphere.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE]),
};

fn main() {
    raystages::run(&STAGE)
}
