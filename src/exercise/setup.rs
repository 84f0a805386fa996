//! The setups an exercise is checked in: the lecture's view, and others chosen so that every
//! branch of the exercise's function shows (a moved camera, a moved light, inside a sphere, the
//! labelled sky, another scene or depth). A setup is data, declared with its exercise in the
//! stage's file.

use glam::{Vec3, vec3};

use crate::placement::Placement;
use crate::settings::Method;
use crate::sky::Sky;
use crate::tracer::Tuning;

/// Where the camera is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camera {
    /// The scene's own camera.
    Lecture,
    /// The window's orbit about the origin (drag and scroll): `yaw` and `pitch` in radians, at
    /// `zoom` times the lecture's distance.
    Orbit { yaw: f32, pitch: f32, zoom: f32 },
    /// At the centre of sphere `sphere` (in the scene's order), turned by `yaw` and `pitch`.
    InsideSphere { sphere: usize, yaw: f32, pitch: f32 },
}

/// One view an exercise is checked in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// What the where-line calls it: "the light moved".
    pub name: &'static str,
    /// Another stage whose shader (and scenes) the exercise's module is checked in, where its
    /// own stage cannot show a branch (the sky box's unlit material, a textured box); None for
    /// the exercise's own.
    pub stage: Option<&'static str>,
    /// The stage's scene; None for its first.
    pub scene: Option<&'static str>,
    pub sky: Sky,
    pub camera: Camera,
    /// The light's position; None for the scene's own.
    pub light: Option<Vec3>,
    /// The ray depth; None for the scene's own.
    pub depth: Option<u32>,
    /// The weight below which a ray is not traced (`--threshold`); None for the default.
    pub threshold: Option<f32>,
    /// The room taken away, so that rays that leave the objects miss everything.
    pub no_room: bool,
    /// The light's ambient, diffuse and specular terms; None for the scene's own.
    pub light_terms: Option<Vec3>,
    pub method: Method,
    /// `--far` and `--scale`: where the whole scene is placed.
    pub placement: Placement,
    pub stretch: Stretch,
    /// The robust method traces the scene where it is, not about its centre
    /// ([`crate::tracer::Tuning::about_centre`]).
    pub where_it_is: bool,
    /// The image is `size` x `size`.
    pub size: u32,
}

/// How a setup stretches each box, by factors along its axes; None leaves it as it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stretch {
    /// Along the box's own axes (its transforms given the scale): a general affine box, where a
    /// direction's length in box space matters.
    pub box_axes: Option<Vec3>,
    /// Along the world's axes (after its rotation): a sheared box, whose normals only the
    /// inverse transpose turns right.
    pub world_axes: Option<Vec3>,
}

/// The lecture's view, at the lecture's 512 x 512: the image the guide shows.
pub const LECTURE: Setup = Setup {
    name: "the lecture's view",
    stage: None,
    scene: None,
    sky: Sky::Sea,
    camera: Camera::Lecture,
    light: None,
    depth: None,
    threshold: None,
    no_room: false,
    light_terms: None,
    method: Method::Lecture,
    placement: Placement::HOME,
    stretch: Stretch {
        box_axes: None,
        world_axes: None,
    },
    where_it_is: false,
    size: 512,
};

/// The other setups are smaller: a mistake covers whole surfaces, and each setup is traced
/// twice per check.
const SMALL: u32 = 256;

/// The camera orbited up and round, about no axis of the scene's: the objects' other sides.
pub const CAMERA_MOVED: Setup = LECTURE.named("the camera moved").camera(Camera::Orbit {
    yaw: 0.7,
    pitch: -0.45,
    zoom: 1.15,
});

/// The light moved to the other side, low and behind the objects: other shadows and highlights,
/// and surfaces that face away from it.
pub const LIGHT_MOVED: Setup = LECTURE.named("the light moved").light(vec3(-5.5, 1.5, -7.0));

/// The camera inside the scene's first sphere: every hit starts inside.
pub const INSIDE_SPHERE: Setup = LECTURE.named("inside the sphere").camera(Camera::InsideSphere {
    sphere: 0,
    yaw: 0.4,
    pitch: 0.25,
});

/// The sky box's labelled faces, in the lecture's view.
pub const LABELLED_SKY: Setup = LECTURE.named("the labelled sky").sky(Sky::Labelled);

/// The labelled faces, the camera turned round to face 5, behind the lecture's camera, with
/// a wall and the ceiling beside it.
pub const LABELLED_BEHIND: Setup = LABELLED_SKY
    .named("the labelled sky, looking back")
    .camera(Camera::Orbit {
        yaw: 2.6,
        pitch: 0.5,
        zoom: 1.0,
    });

impl Setup {
    pub const fn named(self, name: &'static str) -> Setup {
        Setup {
            name,
            size: SMALL,
            ..self
        }
    }

    pub const fn camera(self, camera: Camera) -> Setup {
        Setup { camera, ..self }
    }

    pub const fn light(self, at: Vec3) -> Setup {
        Setup {
            light: Some(at),
            ..self
        }
    }

    pub const fn scene(self, scene: &'static str) -> Setup {
        Setup {
            scene: Some(scene),
            ..self
        }
    }

    pub const fn sky(self, sky: Sky) -> Setup {
        Setup { sky, ..self }
    }

    pub const fn depth(self, depth: u32) -> Setup {
        Setup {
            depth: Some(depth),
            ..self
        }
    }

    pub const fn method(self, method: Method) -> Setup {
        Setup { method, ..self }
    }

    /// Traced where it is by the robust method too: far away, the step past a point's bound then
    /// shows, which about the scene's centre it hardly does.
    pub const fn where_it_is(self) -> Setup {
        Setup {
            where_it_is: true,
            ..self
        }
    }

    /// How the judge's tracers of this setup run: about the scene's centre by the robust method,
    /// unless the setup is traced where it is.
    pub fn tuning(&self) -> Tuning {
        Tuning {
            about_centre: !self.where_it_is,
            ..Tuning::default()
        }
    }

    pub const fn far(self, far: f64) -> Setup {
        Setup {
            placement: Placement { far, ..self.placement },
            ..self
        }
    }

    pub const fn threshold(self, threshold: f32) -> Setup {
        Setup {
            threshold: Some(threshold),
            ..self
        }
    }

    pub const fn without_room(self) -> Setup {
        Setup { no_room: true, ..self }
    }

    /// The light's ambient, diffuse and specular terms.
    pub const fn light_terms(self, ads: Vec3) -> Setup {
        Setup {
            light_terms: Some(ads),
            ..self
        }
    }

    pub const fn scale(self, scale: f64) -> Setup {
        Setup {
            placement: Placement {
                scale,
                ..self.placement
            },
            ..self
        }
    }

    pub const fn stretch_world(self, by: Vec3) -> Setup {
        Setup {
            stretch: Stretch {
                world_axes: Some(by),
                ..self.stretch
            },
            ..self
        }
    }

    pub const fn in_stage(self, stage: &'static str) -> Setup {
        Setup {
            stage: Some(stage),
            ..self
        }
    }

    pub const fn stretch(self, by: Vec3) -> Setup {
        Setup {
            stretch: Stretch {
                box_axes: Some(by),
                ..self.stretch
            },
            ..self
        }
    }
}
