//! Stage 2: plain ray casting (the book's Program 16.2).
//!
//! Builds on stage 1's compute dispatch: an invocation casts a ray for each of its pixels (one in
//! the lecture, four here) from the lecture's pinhole camera and writes the colour of the closest hit, a sphere (the quadratic) or an
//! axis-aligned box (the slab test), into a storage texture. The texture is cleared to pink
//! first, so a pixel the shader never wrote shows; a miss is black.

use raystages::exercise::setup::{self, Camera, Setup};
use raystages::exercise::{Checked, Exercise};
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
    exercises: &[SPHERE_EX, BOX_EX],
};

// Flat colours show neither the normal nor the face, so both exercises are checked lit as well,
// in stage 3's shader (the course's lighting, the learner's module).
const LIT_CAMERA_MOVED: Setup = setup::CAMERA_MOVED
    .named("the camera moved, lit (stage 3)")
    .in_stage("stage3");

const SPHERE_EX: Exercise = Exercise {
    name: "sphere",
    title: "the ray and the sphere",
    module: "sphere",
    stub: include_str!("../shaders/exercises/sphere.wgsl"),
    hints: include_str!("../shaders/exercises/sphere.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::INSIDE_SPHERE,
        // The far root for the near one shows the sphere's back, which faces away.
        LIT_CAMERA_MOVED,
        // From inside, `inside` turns the normal round to face the ray.
        setup::INSIDE_SPHERE
            .named("inside the sphere, lit (stage 3)")
            .in_stage("stage3"),
    ]),
};

const BOX_EX: Exercise = Exercise {
    name: "box",
    title: "the ray and the box: the slab test",
    module: "box",
    stub: include_str!("../shaders/exercises/box.wgsl"),
    hints: include_str!("../shaders/exercises/box.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        // Each face's shading follows the axis of its slab: three faces seen from above.
        LIT_CAMERA_MOVED,
        // The camera at (-1, -0.5, 1), inside the green box, looking at the origin: the far slabs.
        setup::LECTURE
            .named("inside the box, lit (stage 3)")
            .camera(Camera::Orbit {
                yaw: -0.785,
                pitch: 0.34,
                zoom: 0.3,
            })
            .in_stage("stage3"),
        // The sky box is hit from inside only, and its axis picks the face's image.
        setup::LABELLED_SKY
            .named("stage 7's labelled sky box")
            .in_stage("stage7"),
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
