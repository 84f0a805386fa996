//! Stage 7: a sky box (the book's Programs 16.7-16.8).
//!
//! Builds on stage 6: `WORLD_ROOM` replaces `WORLD`, adding two new shapes. `ROOM` is a big box
//! seen from inside, each face showing its own unlit image; which image goes on which face is
//! the lecture's "left or right?" question (see `room.wgsl`). `PLANE` is a bounded floor with the
//! procedural checkerboard.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage7",
    title: "a skybox",
    program: "16.7-16.8",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "stage 6 in a sky box over a checkerboard",
        build: scenes::program_16_8,
        depth: 1,
    }],
    exercises: &[ROOM_FACES],
};

const ROOM_FACES: Exercise = Exercise {
    name: "room",
    title: "the sky box's faces",
    module: "room",
    stub: include_str!("../shaders/exercises/room.wgsl"),
    hints: include_str!("../shaders/exercises/room.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE, setup::LABELLED_SKY, setup::LABELLED_BEHIND]),
};

fn main() {
    raystages::run(&STAGE)
}
