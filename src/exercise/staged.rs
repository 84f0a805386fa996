//! A setup in its stage: the stage whose shader it traces, and that stage's scene as the setup
//! places it.

use glam::Mat4;
use image::RgbaImage;

use super::setup::{Camera, Setup};
use crate::controls::Orbit;
use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::settings::RenderOptions;
use crate::stage::Stage;

impl Setup {
    /// The stage whose shader the setup traces: its own, or `exercise_stage`.
    pub fn stage(&self, exercise_stage: &'static Stage) -> Result<&'static Stage> {
        match self.stage {
            None => Ok(exercise_stage),
            Some(name) => crate::stages::by_name(name)
                .ok_or_else(|| Error::runtime(format!("the setup {:?} names no stage {name:?}", self.name))),
        }
    }

    /// The stage's scene as this setup has it, its texture layers, and the render's options.
    pub fn load(&self, stage: &Stage) -> Result<(Scene, Vec<RgbaImage>, RenderOptions)> {
        let (scene, options) = self.scene_and_options(stage)?;
        let layers = crate::assets::load_layers(&scene.textures, None)?;
        Ok((scene, layers, options))
    }

    /// [`Setup::load`] without decoding the texture images: the scene and the render's options.
    pub fn scene_and_options(&self, stage: &Stage) -> Result<(Scene, RenderOptions)> {
        let name = self.scene_name(stage);
        let choice = stage.scene(name).ok_or_else(|| {
            Error::runtime(format!(
                "{}: the setup {:?} names no scene of it",
                stage.name, self.name
            ))
        })?;
        let scene = self.place((choice.build)().with_sky(self.sky))?;
        let options = RenderOptions {
            width: self.size,
            height: self.size,
            max_depth: self.depth.unwrap_or(choice.depth),
            threshold: self.threshold.unwrap_or(crate::settings::DEFAULT_THRESHOLD),
            method: self.method,
            ..RenderOptions::default()
        };
        Ok((scene, options))
    }

    /// The scene's name in `stage`.
    pub fn scene_name(&self, stage: &Stage) -> &'static str {
        self.scene.unwrap_or(stage.scenes[0].name)
    }

    /// `scene` with this setup's camera and light, moved as far as it says.
    pub fn place(&self, mut scene: Scene) -> Result<Scene> {
        let camera = match self.camera {
            Camera::Lecture => None,
            Camera::Orbit { yaw, pitch, zoom } => {
                let mut orbit = Orbit::for_scene(&scene);
                orbit.yaw = yaw;
                orbit.pitch = pitch;
                orbit.distance *= zoom;
                Some(orbit.world_from_camera())
            }
            Camera::InsideSphere { sphere, yaw, pitch } => {
                let centre = scene
                    .spheres
                    .get(sphere)
                    .ok_or_else(|| Error::runtime(format!("the setup {:?} needs sphere {sphere}", self.name)))?
                    .center;
                Some(Mat4::from_translation(centre) * Mat4::from_rotation_y(yaw) * Mat4::from_rotation_x(pitch))
            }
        };
        if let Some(m) = camera {
            scene.camera.world_from_camera = m;
        }
        if let Some(at) = self.light {
            scene.light.position = at;
        }
        if let Some(ads) = self.light_terms {
            (scene.light.ambient, scene.light.diffuse, scene.light.specular) = (ads.x, ads.y, ads.z);
        }
        if self.no_room {
            scene.room = None;
        }
        if let Some(by) = self.stretch.box_axes {
            for b in &mut scene.boxes {
                b.world_from_box *= Mat4::from_scale(by);
                b.box_from_world = Mat4::from_scale(by.recip()) * b.box_from_world;
            }
        }
        if let Some(by) = self.stretch.world_axes {
            // About each box's own centre, so that it stays where it was.
            for b in &mut scene.boxes {
                let centre = b.world_from_box.transform_point3(0.5 * (b.mins + b.maxs));
                let about = Mat4::from_translation(centre) * Mat4::from_scale(by) * Mat4::from_translation(-centre);
                b.world_from_box = about * b.world_from_box;
                b.box_from_world *= about.inverse();
            }
        }
        Ok(if self.placement.is_home() {
            scene
        } else {
            scene.placed(self.placement)
        })
    }
}
