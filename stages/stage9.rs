//! Stage 9: refraction (the book's Program 16.10).
//!
//! Builds on stage 8: `REFRACT` replaces `REFLECT`. A glass sphere bends the ray twice, going in
//! (ratio 0.66667) and coming out (1.5): two secondary rays. Where `refract` finds total
//! internal reflection it returns the zero vector, and the ray is mirrored instead, so no
//! zero-direction ray is ever traced.

use glam::vec3;
use raystages::exercise::setup::{self, Camera, Setup};
use raystages::exercise::{Checked, Exercise};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage9",
    title: "refraction",
    program: "16.10",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, UNLIT, SHADOW, REFRACT,
        MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a glass sphere before a brick box",
        build: scenes::program_16_10,
        depth: 3,
    }],
    exercises: &[GLASS, TOTAL],
};

/// The light behind the glass: the highlights it shows depend on the direction each is seen from.
const LIGHT_BEHIND: Setup = setup::LECTURE
    .named("the light behind the glass")
    .light(vec3(1.0, 0.2, 1.8));

/// The light inside the glass: the exit is lit, from within, and its highlight depends on the ray
/// that reached it (from outside, the sphere shadows its own far side).
const LIGHT_INSIDE: Setup = setup::LECTURE
    .named("the light inside the glass")
    .light(vec3(0.6, 0.3, 3.0));

/// Inside the glass but off its centre, so that rays cross the surfaces at an angle: from the
/// centre every ray meets the sphere square, where no ratio bends it. From inside, the second
/// bend is at the box, the floor or a sky box wall, beyond which the last ray sees nothing.
const OFF_CENTRE: Setup = setup::LECTURE
    .named("inside the glass, off its centre")
    .camera(Camera::Orbit {
        yaw: 0.0,
        pitch: 0.0,
        zoom: 0.65,
    });

const GLASS: Exercise = Exercise {
    name: "refract",
    title: "the refracted rays, in and out",
    module: "refract",
    stub: include_str!("../shaders/exercises/refract.wgsl"),
    hints: include_str!("../shaders/exercises/refract.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        LIGHT_BEHIND,
        LIGHT_INSIDE,
        setup::INSIDE_SPHERE,
        OFF_CENTRE,
        // From inside, without the room, the ray bent out of the glass can miss everything:
        // the lecture's white for a miss at the second level.
        setup::INSIDE_SPHERE
            .named("inside the sphere, the room taken away")
            .without_room(),
    ]),
};

/// Total internal reflection happens only where the leaving bend (ratio 1.5) meets a surface past
/// the critical angle: from inside the sphere.
const TOTAL: Exercise = Exercise {
    name: "tir",
    title: "total internal reflection",
    module: "refract",
    stub: include_str!("../shaders/exercises/tir.wgsl"),
    hints: include_str!("../shaders/exercises/tir.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        setup::INSIDE_SPHERE,
        OFF_CENTRE,
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
