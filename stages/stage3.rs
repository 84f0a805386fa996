//! Stage 3: ADS (Phong) lighting (the book's Program 16.3).
//!
//! Builds on stage 2: flat colours (`FLAT`) give way to ambient, diffuse and specular lighting
//! from one point light (`PHONG`). Program 16.3 has no shadow test yet, so every point sees the
//! light (`UNSHADOWED`, which stage 4 replaces).

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage3",
    title: "ADS (Phong) lighting",
    program: "16.3",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ALIGNED, WORLD, COLOR, PHONG, UNSHADOWED, TRACE, MAIN,
    ],
    scenes: &[scenes::SPHERE_AND_BOX],
    exercises: &[LIGHTING],
};

const LIGHTING: Exercise = Exercise {
    name: "phong",
    title: "ADS lighting",
    module: "phong",
    stub: include_str!("../shaders/exercises/phong.wgsl"),
    hints: include_str!("../shaders/exercises/phong.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE]),
};

fn main() {
    raystages::run(&STAGE)
}
