//! Stage 6: textures (the book's Program 16.6).
//!
//! Builds on stage 5: `TEXTURE` replaces `COLOR`. The sphere wears an earth, mapped by its
//! normal's longitude and latitude, and each face of the box a brick image; both are sampled
//! with `textureSampleLevel` (compute shaders have no implicit mip level) and lit as before.
//! `--texture IMAGE` puts your own picture on the sphere.

use raystages::exercise::{Checked, Exercise, setup};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage6",
    title: "textures",
    program: "16.6",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, WORLD, TEXTURE, PHONG, SHADOW, TRACE, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "an earth and a brick box",
        build: scenes::program_16_6,
        depth: 1,
    }],
    exercises: &[TEXTURES],
};

const TEXTURES: Exercise = Exercise {
    name: "texture",
    title: "textures",
    module: "texture",
    stub: include_str!("../shaders/exercises/texture.wgsl"),
    hints: include_str!("../shaders/exercises/texture.hints"),
    checked: Checked::Images(&[setup::LECTURE, setup::CAMERA_MOVED, setup::LIGHT_MOVED, setup::INSIDE_SPHERE]),
};

fn main() {
    raystages::run(&STAGE)
}
