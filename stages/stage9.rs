//! Stage 9: refraction (the book's Program 16.10).
//!
//! Builds on stage 8: `REFRACT` replaces `REFLECT`. A glass sphere bends the ray twice, going in
//! (ratio 0.66667) and coming out (1.5): two secondary rays. Where `refract` finds total
//! internal reflection it returns the zero vector, and the ray is mirrored instead, so no
//! zero-direction ray is ever traced.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage9",
    title: "refraction",
    program: "16.10",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, SHADOW, REFRACT, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a glass sphere before a brick box",
        build: scenes::program_16_10,
        depth: 3,
    }],
    exercises: &[GLASS],
};

const GLASS: Exercise = Exercise {
    name: "refract",
    title: "the refracted rays",
    module: "refract",
    stub: include_str!("../shaders/exercises/refract.wgsl"),
    hints: include_str!("../shaders/exercises/refract.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE, setup::LABELLED_BEHIND]),
};

fn main() {
    raystages::run(&STAGE)
}
