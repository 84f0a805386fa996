//! A surface's material: its colour or pattern, the lecture's ADS terms, and the shares of the
//! mirror and refracted rays.

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// `Material::pattern` values.
pub const PATTERN_COLOR: u32 = 0;
pub const PATTERN_TEXTURE: u32 = 1;
pub const PATTERN_CHECKER: u32 = 2;
pub const PATTERN_ROOM_FACES: u32 = 3;

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Material {
    pub color: Vec3,
    /// The texture layer (the first of six for [`PATTERN_ROOM_FACES`]), or -1.
    pub texture: i32,
    pub ambient: f32,
    pub diffuse: f32,
    pub specular: f32,
    pub shininess: f32,
    /// What a hit adds: lighting x (base x albedo + reflect x reflected + refract x refracted).
    pub base: f32,
    pub reflect: f32,
    pub refract: f32,
    /// n1/n2 going in; coming out uses the reciprocal.
    pub ior_ratio: f32,
    pub pattern: u32,
    /// 1 for the sky box, which shows its image without lighting.
    pub unlit: u32,
    pub _pad: [u32; 2],
}

impl Material {
    /// The lecture's material: ambient 0.2, diffuse 0.7, specular 1.0, shininess 50.
    pub fn lecture(color: Vec3) -> Material {
        Material {
            color,
            texture: -1,
            ambient: 0.2,
            diffuse: 0.7,
            specular: 1.0,
            shininess: 50.0,
            base: 1.0,
            reflect: 0.0,
            refract: 0.0,
            ior_ratio: 1.0,
            pattern: PATTERN_COLOR,
            unlit: 0,
            _pad: [0; 2],
        }
    }

    /// Coloured by texture layer `layer` instead of `color`.
    pub fn textured(self, layer: i32) -> Material {
        Material {
            texture: layer,
            pattern: PATTERN_TEXTURE,
            ..self
        }
    }

    /// The lecture's 24 x 24 black and white checkerboard.
    pub fn checker(self) -> Material {
        Material {
            pattern: PATTERN_CHECKER,
            ..self
        }
    }

    /// An unlit sky box showing layers `first..first + 6`, one per face.
    pub fn sky(first: i32) -> Material {
        Material {
            texture: first,
            pattern: PATTERN_ROOM_FACES,
            unlit: 1,
            ..Material::lecture(Vec3::ONE)
        }
    }

    /// How much of the surface's own colour, the mirror ray and the refracted ray it shows.
    pub fn weights(self, base: f32, reflect: f32, refract: f32) -> Material {
        Material {
            base,
            reflect,
            refract,
            ..self
        }
    }

    pub fn ior_ratio(self, ior_ratio: f32) -> Material {
        Material { ior_ratio, ..self }
    }

    pub fn ambient(self, ambient: f32) -> Material {
        Material { ambient, ..self }
    }

    pub fn diffuse(self, diffuse: f32) -> Material {
        Material { diffuse, ..self }
    }

    pub fn shininess(self, shininess: f32) -> Material {
        Material { shininess, ..self }
    }

    /// How many secondary rays a hit on this material can spawn (total internal reflection
    /// folds the refracted ray into the mirror ray, so never more than this).
    pub fn branching(&self) -> u32 {
        u32::from(self.reflect != 0.0) + u32::from(self.refract != 0.0)
    }
}
