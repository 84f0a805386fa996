//! Stage 6: textures (the book's Program 16.6).
//!
//! Builds on stage 5: `TEXTURE` replaces `COLOR`. The sphere wears an earth, mapped by its
//! normal's longitude and latitude, and each face of the box a brick image; both are sampled
//! with `textureSampleLevel` (compute shaders have no implicit mip level) and lit as before.
//! `--texture IMAGE` puts your own picture on the sphere.

use glam::vec3;
use raystages::exercise::setup::Camera;
use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage6",
    title: "textures",
    program: "16.6",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, WORLD, TEXTURE, PHONG, LIT, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "an earth and a brick box",
        build: scenes::program_16_6,
        depth: 1,
    }],
    exercises: &[TEXTURES, BOX_UV],
};

const TEXTURES: Exercise = Exercise {
    name: "texture",
    title: "textures",
    module: "texture",
    stub: include_str!("../shaders/exercises/texture.wgsl"),
    hints: include_str!("../shaders/exercises/texture.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        setup::INSIDE_SPHERE,
        // The patterns stage 6 does not show: stage 7's checkerboard floor and sky box, one
        // image per face, and stage 10's plain cyan room.
        setup::LABELLED_SKY
            .named("the checkerboard and the labelled sky (stage 7)")
            .in_stage("stage7"),
        setup::LECTURE.named("a plain colour (stage 10)").in_stage("stage10"),
    ]),
};

const BOX_UV: Exercise = Exercise {
    name: "box_uv",
    title: "the box's texture coordinates",
    module: "box",
    stub: include_str!("../shaders/exercises/box_uv.wgsl"),
    hints: include_str!("../shaders/exercises/box_uv.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        // The faces the other views do not show.
        setup::LECTURE
            .named("from below, behind, the light beside the camera")
            .camera(Camera::Orbit {
                yaw: 4.2,
                pitch: 0.5,
                zoom: 1.0,
            })
            .light(vec3(-4.0, -3.0, -2.0)),
        // Stage 10's ice box, longest along its y axis, where stage 6's is along z.
        setup::LECTURE.named("a taller box (stage 10)").in_stage("stage10"),
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
