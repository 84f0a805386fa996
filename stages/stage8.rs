//! Stage 8: reflection (the book's Program 16.9).
//!
//! Builds on stage 7: `REFLECT` replaces `TRACE`. A hit on the mirror box sends one secondary
//! ray, `reflect(d, n)` from just off the surface, and shows what it sees times the lighting.

use glam::vec3;
use raystages::exercise::setup::{self, Setup};
use raystages::exercise::{Checked, Exercise};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage8",
    title: "reflection",
    program: "16.9",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, UNLIT, SHADOW, REFLECT,
        MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a small earth beside a mirror box",
        build: scenes::program_16_9,
        depth: 2,
    }],
    exercises: &[MIRROR_RAY, MIRROR],
};

/// The light on the right, in front of the box: the mirror's own highlight, and those of what it
/// shows, where each is seen from matters.
const LIGHT_RIGHT: Setup = setup::LECTURE
    .named("the light on the right")
    .light(vec3(3.0, 1.0, 3.0));

/// Both exercises write `raytrace`. In the room every ray ends on a wall, so the misses show
/// only with the room taken away; from inside the sphere no mirror shows. The labelled sky
/// shows a ray mirrored the wrong way.
const SETUPS: &[Setup] = &[
    setup::LECTURE,
    setup::CAMERA_MOVED,
    LIGHT_RIGHT,
    setup::LIGHT_MOVED,
    setup::LABELLED_BEHIND,
    setup::LECTURE.named("the room taken away").without_room(),
];

const MIRROR_RAY: Exercise = Exercise {
    name: "reflect",
    title: "the mirror ray",
    module: "reflect",
    stub: include_str!("../shaders/exercises/reflect.wgsl"),
    hints: include_str!("../shaders/exercises/reflect.hints"),
    checked: Checked::Images(SETUPS),
};

const MIRROR: Exercise = Exercise {
    name: "mirror",
    title: "what the mirror shows",
    module: "reflect",
    stub: include_str!("../shaders/exercises/mirror.wgsl"),
    hints: include_str!("../shaders/exercises/mirror.hints"),
    checked: Checked::Images(SETUPS),
};

fn main() {
    raystages::run(&STAGE)
}
