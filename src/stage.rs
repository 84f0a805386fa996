//! What a stage is: its shader modules and its scene(s). A stage binary declares one and hands
//! it to [`crate::run`].

use std::path::Path;

use image::RgbaImage;

use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::shader::{Features, Module};
use crate::sky::Sky;

/// One scene a stage can trace.
#[derive(Clone, Copy, Debug)]
pub struct SceneChoice {
    /// The `--scene` name.
    pub name: &'static str,
    pub about: &'static str,
    pub build: fn() -> Scene,
    /// The maximum ray depth the book uses for it (stage 10's default `--depth`).
    pub depth: u32,
}

impl SceneChoice {
    /// The scene and its texture layers from `assets/`; `texture` replaces the first layer
    /// (`--texture`).
    pub fn load(&self, texture: Option<&Path>) -> Result<(Scene, Vec<RgbaImage>)> {
        self.load_with(texture, Sky::Sea)
    }

    /// Whether the scene shows the sky box's faces (`--sky`).
    pub fn has_sky(&self) -> bool {
        (self.build)().has_sky()
    }

    /// [`SceneChoice::load`], with its sky box showing `sky`'s faces.
    pub fn load_with(&self, texture: Option<&Path>, sky: Sky) -> Result<(Scene, Vec<RgbaImage>)> {
        let scene = (self.build)().with_sky(sky);
        let layers = crate::assets::load_layers(&scene.textures, texture)?;
        Ok((scene, layers))
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Stage {
    /// "stage4": the binary, the default output file and the snapshot's name.
    pub name: &'static str,
    /// What the stage adds, in a few words.
    pub title: &'static str,
    /// The book program(s) it follows.
    pub program: &'static str,
    /// The shader, in order; the framework prepends only computed constants.
    pub modules: &'static [Module],
    /// The first is the default.
    pub scenes: &'static [SceneChoice],
    /// What the learner writes, in the lecture's order.
    pub exercises: &'static [crate::exercise::spec::Exercise],
}

impl Stage {
    pub fn scene(&self, name: &str) -> Option<&SceneChoice> {
        self.scenes.iter().find(|s| s.name == name)
    }

    /// What its modules bring: a stack (and so a depth and a threshold), textures.
    pub fn features(&self) -> Features {
        Features::of(self.modules)
    }

    /// The scene called `scene` and its texture layers; `texture` replaces the first layer.
    pub fn load(&self, scene: &str, texture: Option<&Path>, sky: Sky) -> Result<(Scene, Vec<RgbaImage>)> {
        self.scene(scene)
            .ok_or_else(|| Error::usage(format!("unknown scene {scene:?}")))?
            .load_with(texture, sky)
    }

    /// Whether any of its scenes shows the sky box's faces (`--sky`).
    pub fn has_sky(&self) -> bool {
        self.scenes.iter().any(SceneChoice::has_sky)
    }

    /// The file a render is written to by default: `stage4.png`, or `stage10-mirrors.png` for
    /// a scene other than the first.
    pub fn default_output(&self, scene: &str) -> String {
        if self.scenes.first().is_some_and(|s| s.name == scene) {
            format!("{}.png", self.name)
        } else {
            format!("{}-{scene}.png", self.name)
        }
    }
}
