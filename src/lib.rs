//! raystages: GPU ray tracing in compute shaders, stage by stage, after chapter 16 of Gordon &
//! Clevenger's *Computer Graphics Programming in OpenGL with C++*.
//!
//! This crate is the framework that every stage shares. A stage (`stages/stageN.rs`) names its
//! shader modules and its scene, and calls [`run`].
//!
//! - What a stage is: [`stage`], its shader modules ([`shader`]) and its scenes ([`scene`],
//!   [`scenes`]); every stage, in order: [`stages`].
//! - What a render is asked for: [`settings`], shared with the command line ([`cli`]) and the
//!   CPU reference tracer (in the `raystages-lab` crate, `lab/`).
//! - The shader's prelude that Rust writes ([`generated`]), the GPU ([`gpu`]) and the compute
//!   ray tracer ([`tracer`]).
//! - The ways a stage runs: [`app`] (headless or in the [`window`], with the keys of
//!   [`controls`]), and stage 1's [`add`].
//! - The learner's checker: the snapshots as the lecture's images ([`check`]) and each stage's
//!   exercise ([`exercise`]); where methods fail, the scene moved far away or scaled
//!   ([`placement`]); images that converge, a sample a frame ([`progressive`]).
//! - Files: the checkout's folders ([`paths`]), [`png`] output, the textures ([`assets`]).

pub mod add;
pub mod app;
pub mod assets;
pub mod check;
pub mod cli;
pub mod controls;
pub mod error;
pub mod exercise;
pub mod generated;
pub mod gpu;
pub mod paths;
pub mod placement;
pub mod png;
pub mod progressive;
pub mod rng;
pub mod scene;
pub mod scenes;
pub mod settings;
pub mod shader;
pub mod sky;
pub mod stage;
#[path = "../stages/mod.rs"]
pub mod stages;
pub mod tolerance;
pub mod tracer;
pub mod window;

// So that the stage files, which are binaries too, name the framework `raystages` in the
// library as well.
extern crate self as raystages;

pub use app::{exit_on_error, run, run_with_args};
pub use error::{Error, Result};
pub use gpu::Gpu;
pub use placement::Placement;
pub use scene::{Material, Scene};
pub use settings::{Method, RenderOptions};
pub use stage::{SceneChoice, Stage};
pub use tracer::{Rendered, Tracer};
