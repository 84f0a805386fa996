//! Stage 5: an oriented box (the book's Program 16.5).
//!
//! Builds on stage 4: `ORIENTED` replaces `ALIGNED`. The ray is moved into the box's own space
//! with `box_from_world`, the same slab test runs there, and the normal comes back with the
//! inverse transpose. Both matrices are made once on the CPU with glam.

use glam::{Vec3, vec3};
use raystages::exercise::setup::Camera;
use raystages::exercise::{Checked, Exercise, Setup, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage5",
    title: "an oriented (rotated) box",
    program: "16.5",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, WORLD, COLOR, PHONG, LIT, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a red sphere and a rotated green box",
        build: scenes::program_16_5,
        depth: 1,
    }],
    exercises: &[ORIENTED_BOX, BOX_NORMAL],
};

/// The box stretched along its own axes: no longer only rotated and moved, so the length of a
/// direction moved between the spaces changes (the ray's, the normal's).
const STRETCH: Vec3 = vec3(1.6, 0.6, 1.3);
const STRETCHED: Setup = setup::LECTURE.named("the box stretched").stretch(STRETCH);

/// The stretched box then stretched along the world's axes, after its rotation: sheared, so
/// that only the inverse transpose turns its normals right (`world_from_box` turns them off
/// their faces, which a stretch along the box's own axes alone does not).
const SHEAR: Vec3 = vec3(1.8, 0.6, 1.0);
const SHEARED: Setup = STRETCHED.named("the box stretched and sheared").stretch_world(SHEAR);

const ORIENTED_BOX: Exercise = Exercise {
    name: "oriented",
    title: "an oriented box",
    module: "oriented",
    stub: include_str!("../shaders/exercises/oriented.wgsl"),
    hints: include_str!("../shaders/exercises/oriented.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        // The box seen through the sphere's place: a box hit must be nearer than the best.
        setup::LIGHT_MOVED
            .named("the light moved, the camera behind the sphere")
            .camera(Camera::Orbit {
                yaw: 2.5,
                pitch: -0.15,
                zoom: 1.6,
            }),
        SHEARED,
        // Stage 6's brick box shows the texture coordinates, which stage 5's plain box does not.
        setup::CAMERA_MOVED
            .named("the textured box (stage 6), the camera moved")
            .in_stage("stage6"),
        // Rays that leave a glass box from inside (`inside`).
        setup::LECTURE
            .named("clear cubes (stage 10)")
            .in_stage("stage10")
            .scene("cubes"),
    ]),
};

const BOX_NORMAL: Exercise = Exercise {
    name: "box_normal",
    title: "the normal back to world space",
    module: "oriented",
    stub: include_str!("../shaders/exercises/box_normal.wgsl"),
    hints: include_str!("../shaders/exercises/box_normal.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        STRETCHED,
        setup::LIGHT_MOVED
            .named("the box stretched, the light moved")
            .stretch(STRETCH),
        SHEARED,
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
