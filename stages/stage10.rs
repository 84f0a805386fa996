//! Stage 10: many rays (the book's Programs 16.11-16.13).
//!
//! Builds on stage 9: `STACK` replaces `REFRACT`. WGSL, like GLSL, has no recursion, so the ray
//! tree is walked with an explicit stack of pending rays, each with its weight in the pixel,
//! sized from the scene and `--depth` rather than the book's fixed 100 entries. Rays whose
//! weight is at most `--threshold` are not traced. The stage prints the rays traced per pixel,
//! which answers the lecture's last question: how many rays are needed?

use raystages::exercise::setup::{self, Setup};
use raystages::exercise::{Checked, Exercise};
use raystages::shader::*;
use raystages::{SceneChoice, Stage, scenes};

pub const STAGE: Stage = Stage {
    name: "stage10",
    title: "many rays: an explicit ray stack",
    program: "16.11-16.13",
    modules: &[
        SCENE, RAY, CAMERA, SPHERE, BOX, ORIENTED, PLANE, ROOM, WORLD_ROOM, TEXTURE, PHONG, UNLIT, SHADOW, STACK, MAIN,
    ],
    scenes: &[
        SceneChoice {
            name: "combined",
            about: "a glass sphere and an ice box in a cyan room (16.11-16.12)",
            build: scenes::program_16_12,
            depth: 4,
        },
        SceneChoice {
            name: "mirrors",
            about: "the hall of mirrors (16.13)",
            build: scenes::program_16_13,
            depth: 14,
        },
        SceneChoice {
            name: "spheres",
            about: "reflective, refractive, and both, side by side",
            build: scenes::three_spheres,
            depth: 6,
        },
        SceneChoice {
            name: "cubes",
            about: "stars through two clear cubes, 5 rays",
            build: scenes::two_cubes,
            depth: 5,
        },
    ],
    exercises: &[WALK, CUT_OFF],
};

const SPHERES: Setup = setup::LECTURE.named("the three spheres").scene("spheres");

/// The cubes do not reflect: total internal reflection inside them is their only mirror ray.
const CUBES: Setup = setup::LECTURE.named("the two cubes").scene("cubes");

const WALK: Exercise = Exercise {
    name: "stack",
    title: "the ray stack",
    module: "stack",
    stub: include_str!("../shaders/exercises/stack.wgsl"),
    hints: include_str!("../shaders/exercises/stack.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::CAMERA_MOVED,
        setup::LIGHT_MOVED,
        setup::INSIDE_SPHERE,
        SPHERES,
        CUBES,
        setup::LECTURE.named("the hall of mirrors").scene("mirrors"),
        setup::LECTURE.named("2 rays deep").depth(2),
    ]),
};

/// The check compares the ray trees too, so a cut-off that traces other rays fails even where
/// the image is the same. Other thresholds show a cut-off that ignores `--threshold`, or takes
/// some other measure of the weight than its largest channel; at 0, only a ray of weight 0 is
/// cut. The cubes 12 deep: their zero-weight mirror rays, if traced, swamp the walk.
const CUT_OFF: Exercise = Exercise {
    name: "cutoff",
    title: "the weight cut-off",
    module: "stack",
    stub: include_str!("../shaders/exercises/cutoff.wgsl"),
    hints: include_str!("../shaders/exercises/cutoff.hints"),
    checked: Checked::Images(&[
        setup::LECTURE,
        setup::INSIDE_SPHERE,
        SPHERES,
        setup::LECTURE
            .named("the lecture's view, threshold 0.05")
            .threshold(0.05),
        setup::LECTURE.named("the lecture's view, threshold 0").threshold(0.0),
        setup::LECTURE
            .named("the two cubes, 12 rays deep")
            .scene("cubes")
            .depth(12),
    ]),
};

fn main() {
    raystages::run(&STAGE)
}
