//! Stage 8: reflection (the book's Program 16.9).
//!
//! Builds on stage 7: `REFLECT` replaces `TRACE`. A hit on the mirror box sends one secondary
//! ray, `reflect(d, n)` from just off the surface, and shows what it sees times the lighting.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage8",
    title: "reflection",
    program: "16.9",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, SHADOW, REFLECT, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a small earth beside a mirror box",
        build: scenes::program_16_9,
        depth: 2,
    }],
    exercises: &[MIRROR],
};

const MIRROR: Exercise = Exercise {
    name: "reflect",
    title: "the mirror ray",
    module: "reflect",
    stub: include_str!("../shaders/exercises/reflect.wgsl"),
    hints: include_str!("../shaders/exercises/reflect.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE, setup::LABELLED_BEHIND]),
};

fn main() {
    raystages::run(&STAGE)
}
