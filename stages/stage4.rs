//! Stage 4: shadows (the book's Program 16.4).
//!
//! Builds on stage 3: `SHADOW` replaces `UNSHADOWED`. A ray from just off the hit point towards
//! the light finds whether anything is closer than the light; if so, the point gets only the
//! ambient term.

use glam::vec3;
use raystages::Method;
use raystages::exercise::setup::Camera;
use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage4",
    title: "shadows",
    program: "16.4",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ALIGNED, WORLD, COLOR, PHONG, LIT, SHADOW, TRACE, MAIN,
    ],
    scenes: &[scenes::SPHERE_AND_BOX],
    exercises: &[SHADOW_RAY, ROBUST_OFFSET],
};

const SHADOW_RAY: Exercise = Exercise {
    name: "shadow",
    title: "the shadow ray",
    module: "shadow",
    stub: include_str!("../shaders/exercises/shadow.wgsl"),
    hints: include_str!("../shaders/exercises/shadow.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        setup::INSIDE_SPHERE,
        // The sphere lit across the light, with the box beyond it, which must not shadow it.
        setup::LECTURE
            .named("the light between the objects")
            .light(vec3(-0.2, -0.5, 0.8)),
    ]),
};

/// The robust offset is checked with the robust method, at home and where the lecture's fixed
/// 0.01 fails: in a tiny scene, where it steps past what casts a shadow, and far from the
/// origin, where a hit point's rounding error outgrows it.
const ROBUST_OFFSET: Exercise = Exercise {
    name: "offset",
    title: "the robust offset",
    module: "ray",
    stub: include_str!("../shaders/exercises/offset.wgsl"),
    hints: include_str!("../shaders/exercises/offset.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::LECTURE
            .named("the lecture's view, robust")
            .method(Method::Robust),
        // The whole scene 1000 times smaller: 0.01 jumps past the box that shadows the sphere.
        setup::CAMERA_MOVED
            .named("the camera moved, 1000 times smaller, robust")
            .method(Method::Robust)
            .scale(1e-3),
        setup::LECTURE
            .named("1e5 scene sizes away, robust, traced where it is")
            .method(Method::Robust)
            .far(1e5)
            .where_it_is(),
        setup::LIGHT_MOVED
            .named("the light moved, robust")
            .method(Method::Robust),
        // The box's face on the plane z = 0, lit, where the point's bound is 0 (where it is:
        // about the objects' centre, the face is off z = 0).
        setup::LIGHT_MOVED
            .named("from behind, the light moved, robust, traced where it is")
            .method(Method::Robust)
            .where_it_is()
            .camera(Camera::Orbit {
                yaw: -2.3,
                pitch: -0.3,
                zoom: 2.0,
            }),
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
