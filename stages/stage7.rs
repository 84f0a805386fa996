//! Stage 7: a sky box (the book's Programs 16.7-16.8).
//!
//! Builds on stage 6: `WORLD_ROOM` replaces `WORLD`, adding two new shapes. `ROOM` is a big box
//! seen from inside, each face showing its own unlit image; which image goes on which face is
//! the lecture's "left or right?" question (see `room.wgsl`); `UNLIT` replaces `LIT`, so that the
//! sky box shows its images unlit. `PLANE` is a bounded floor with the procedural checkerboard.

use raystages::exercise::setup::{self, Camera, Setup};
use raystages::exercise::{Checked, Exercise};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage7",
    title: "a sky box and a checkerboard floor",
    program: "16.7-16.8",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, UNLIT, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "stage 6 in a sky box over a checkerboard",
        build: scenes::program_16_8,
        depth: 1,
    }],
    exercises: &[ROOM_FACES, FLOOR],
};

/// The sky is unlit, and from inside the sphere none of it shows: the room's setups are only
/// views, of the sea and of the labelled faces (face 5 from behind the objects).
const ROOM_FACES: Exercise = Exercise {
    name: "room",
    title: "the sky box's faces",
    module: "room",
    stub: include_str!("../shaders/exercises/room.wgsl"),
    hints: include_str!("../shaders/exercises/room.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LABELLED_SKY,
        setup::LABELLED_BEHIND,
    ]),
};

/// The floor seen from below: the two-sided normal faces down, away from the light.
const UNDER_THE_FLOOR: Setup = setup::LECTURE.named("under the floor").camera(Camera::Orbit {
    yaw: 0.3,
    pitch: 0.75,
    zoom: 1.3,
});

/// Stage 10's floor is deeper (16) than wide (12): the checker's scale is the larger, and the
/// half width is an odd number of squares.
const DEEP_FLOOR: Setup = setup::LECTURE.named("stage 10's deeper floor").in_stage("stage10");

/// Stage 10's hall of mirrors: two planes turned upright, whose normals must be moved to the world.
const TURNED_PLANES: Setup = setup::LECTURE
    .named("stage 10's upright mirrors")
    .in_stage("stage10")
    .scene("mirrors");

const FLOOR: Exercise = Exercise {
    name: "floor",
    title: "the floor: a bounded, two-sided plane",
    module: "plane",
    stub: include_str!("../shaders/exercises/floor.wgsl"),
    hints: include_str!("../shaders/exercises/floor.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        UNDER_THE_FLOOR,
        DEEP_FLOOR,
        TURNED_PLANES,
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
