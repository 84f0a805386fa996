//! Stage 9: refraction (the book's Program 16.10).
//!
//! Builds on stage 8: `REFRACT` replaces `REFLECT`. A glass sphere bends the ray twice, going in
//! (ratio 0.66667) and coming out (1.5): two secondary rays. Where `refract` finds total
//! internal reflection it returns the zero vector, and the ray is mirrored instead, so no
//! zero-direction ray is ever traced.

use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage9",
    title: "refraction",
    program: "16.10",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, SHADOW, REFRACT, MAIN,
    ],
    scenes: &[SceneChoice {
        name: "lecture",
        about: "a glass sphere before a brick box",
        build: scenes::program_16_10,
        depth: 3,
    }],
};

fn main() {
    raystages::run(&STAGE)
}
