//! Stage 3: ADS (Phong) lighting (the book's Program 16.3).
//!
//! Builds on stage 2: flat colours (`FLAT`) give way to ambient, diffuse and specular lighting
//! from one point light (`PHONG`), which a hit's colour is multiplied by (`LIT`). Program 16.3
//! has no shadow test yet, so every point sees the light (`UNSHADOWED`, which stage 4 replaces).

use glam::vec3;
use raystages::exercise::{Checked, Exercise, Setup, setup};
use raystages::shader::*;
use raystages::{Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage3",
    title: "ADS (Phong) lighting",
    program: "16.3",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ALIGNED, WORLD, COLOR, PHONG, LIT, UNSHADOWED, TRACE, MAIN,
    ],
    scenes: &[scenes::SPHERE_AND_BOX],
    exercises: &[AMBIENT_DIFFUSE, SPECULAR],
};

/// The camera moved, and the light's terms unlike every material's (0.2, 0.7, 1.0): a term's two
/// factors can no longer stand in for each other, nor a factor of 1 be left out.
const CAMERA_MOVED: Setup = setup::CAMERA_MOVED
    .named("the camera moved, the light's terms changed")
    .light_terms(vec3(0.4, 0.5, 0.3));

/// The lecture's light with no specular term: what the first exercise, which leaves that term to
/// the second, is checked with.
const NO_SPECULAR: glam::Vec3 = vec3(0.2, 0.7, 0.0);

const AMBIENT_DIFFUSE: Exercise = Exercise {
    name: "phong",
    title: "ADS lighting: the ambient and diffuse terms",
    module: "phong",
    stub: include_str!("../shaders/exercises/phong.wgsl"),
    hints: include_str!("../shaders/exercises/phong.hints"),
    checked: Checked::Images(&[
        setup::LECTURE.light_terms(NO_SPECULAR),
        setup::CAMERA_MOVED
            .named("the camera moved, the light's terms changed")
            .light_terms(vec3(0.4, 0.5, 0.0)),
        // Surfaces that face away from the light: the clamp at 0.
        setup::LIGHT_MOVED.light_terms(NO_SPECULAR),
        setup::INSIDE_SPHERE.light_terms(NO_SPECULAR),
        // Stage 3's scene has no shadow: stage 4's show the ambient term outside the light's test.
        setup::LECTURE
            .named("stage 4's shadows")
            .in_stage("stage4")
            .light_terms(NO_SPECULAR),
    ]),
};

const SPECULAR: Exercise = Exercise {
    name: "specular",
    title: "ADS lighting: the specular term",
    module: "phong",
    stub: include_str!("../shaders/exercises/specular.wgsl"),
    hints: include_str!("../shaders/exercises/specular.hints"),
    // The highlight moves with the eye and with the light.
    checked: Checked::Images(&[
        setup::LECTURE,
        CAMERA_MOVED,
        setup::LIGHT_MOVED,
        setup::INSIDE_SPHERE,
        // Stage 3 has no shadow: in stage 4's, the box shades the sphere where the highlight is.
        setup::LECTURE.named("stage 4's shadows").in_stage("stage4"),
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
