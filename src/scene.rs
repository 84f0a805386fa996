//! The scene: what the stages trace, on the CPU and, mirrored field for field, in WGSL
//! (`shaders/scene.wgsl`). It holds only what the lecture's scenes use: spheres, boxes, bounded
//! planes, one room (sky box), one point light and a handful of materials.

mod material;

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};

pub use material::*;

/// Capacities: how many of each a scene may hold (the shaders read them from [`wgsl_constants`]).
pub const MAX_MATERIALS: usize = 8;
pub const MAX_SPHERES: usize = 3;
pub const MAX_BOXES: usize = 2;
pub const MAX_PLANES: usize = 2;

/// How a hit names its object (`Hit.object` in `ray.wgsl`): the kind's first id plus the
/// object's index; -1 is a miss.
pub const OBJECT_SPHERE: i32 = 0;
pub const OBJECT_BOX: i32 = 4;
pub const OBJECT_PLANE: i32 = 8;
pub const OBJECT_ROOM: i32 = 12;

/// A miss's distance: further than anything in a scene, and finite, because lavapipe compiles
/// with fast math and WGSL may assume there is no inf.
pub const T_FAR: f32 = 1.0e30;

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Camera {
    /// A pinhole at the camera's origin looking down its -z, with the image plane at z = -1.
    pub world_from_camera: Mat4,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Light {
    pub position: Vec3,
    pub ambient: f32,
    pub diffuse: f32,
    pub specular: f32,
    /// The scene's global ambient term, added everywhere.
    pub global_ambient: f32,
    pub _pad: f32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Sphere {
    pub center: Vec3,
    pub radius: f32,
    pub material: u32,
    pub _pad: [u32; 3],
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct OrientedBox {
    pub world_from_box: Mat4,
    pub box_from_world: Mat4,
    /// Corners in box space.
    pub mins: Vec3,
    pub material: u32,
    pub maxs: Vec3,
    pub _pad: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Plane {
    pub world_from_plane: Mat4,
    pub plane_from_world: Mat4,
    pub width: f32,
    pub depth: f32,
    pub material: u32,
    pub _pad: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Room {
    /// Its corners, as a box's: the lecture's room spans -20..20 on every axis.
    pub mins: Vec3,
    pub material: u32,
    pub maxs: Vec3,
    pub _pad: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct RenderParams {
    /// The deepest ray of the tree that is traced (the primary ray is depth 1).
    pub max_depth: u32,
    /// Secondary rays whose weight is at most this are not traced.
    pub threshold: f32,
    /// Seeds the antialiasing jitter.
    pub seed: u32,
    /// The image row that the dispatch's first row of invocations traces: 0, except when a long
    /// render is traced in bands of rows.
    pub first_row: u32,
}

impl RenderParams {
    pub fn new(max_depth: u32, threshold: f32, seed: u32) -> RenderParams {
        RenderParams {
            max_depth,
            threshold,
            seed,
            first_row: 0,
        }
    }
}

/// The uniform buffer's contents: `Scene` in `scene.wgsl`. What changes while a stage runs: the
/// camera, the light and the render's parameters; the objects and the materials are constants of the
/// shader ([`crate::generated::objects`]).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SceneUniform {
    pub camera: Camera,
    pub light: Light,
    pub params: RenderParams,
}

/// `world_from_object = T(position) Ry Rx Rz`, the lecture's order, with angles in degrees;
/// returned with its inverse, built from the inverse factors rather than a general inverse.
pub fn placement(position: Vec3, degrees: Vec3) -> (Mat4, Mat4) {
    let r = degrees * (std::f32::consts::PI / 180.0);
    let world_from_object = Mat4::from_translation(position)
        * Mat4::from_rotation_y(r.y)
        * Mat4::from_rotation_x(r.x)
        * Mat4::from_rotation_z(r.z);
    let object_from_world = Mat4::from_rotation_z(-r.z)
        * Mat4::from_rotation_x(-r.x)
        * Mat4::from_rotation_y(-r.y)
        * Mat4::from_translation(-position);
    (world_from_object, object_from_world)
}

/// How many of each object a scene has (what fits).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ObjectCounts {
    pub spheres: u32,
    pub boxes: u32,
    pub planes: u32,
    pub room: bool,
}

/// A scene as the stages build it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: Camera,
    pub light: Light,
    pub materials: Vec<Material>,
    pub spheres: Vec<Sphere>,
    pub boxes: Vec<OrientedBox>,
    pub planes: Vec<Plane>,
    pub room: Option<Room>,
    /// Image files in `assets/`, one texture layer each, in layer order.
    pub textures: Vec<&'static str>,
}

impl Scene {
    /// The lecture's setting, empty: a camera at (0, 0, 5) looking down -z, and the light at
    /// (-3, 2, 4) with ambient 0.2, diffuse 0.7, specular 1.0 under a global ambient of 0.3.
    pub fn lecture() -> Scene {
        Scene {
            camera: Camera {
                world_from_camera: Mat4::from_translation(Vec3::new(0.0, 0.0, 5.0)),
            },
            light: Light {
                position: Vec3::new(-3.0, 2.0, 4.0),
                ambient: 0.2,
                diffuse: 0.7,
                specular: 1.0,
                global_ambient: 0.3,
                _pad: 0.0,
            },
            materials: Vec::new(),
            spheres: Vec::new(),
            boxes: Vec::new(),
            planes: Vec::new(),
            room: None,
            textures: Vec::new(),
        }
    }

    /// Adds a material and returns its index.
    pub fn material(&mut self, m: Material) -> u32 {
        self.materials.push(m);
        (self.materials.len() - 1) as u32
    }

    /// Adds an image from `assets/` as a texture layer and returns the layer.
    pub fn texture(&mut self, file: &'static str) -> i32 {
        self.textures.push(file);
        (self.textures.len() - 1) as i32
    }

    pub fn sphere(&mut self, center: Vec3, radius: f32, material: u32) {
        self.spheres.push(Sphere {
            center,
            radius,
            material,
            _pad: [0; 3],
        });
    }

    /// A box aligned with the world axes, by its corners.
    pub fn aabb(&mut self, mins: Vec3, maxs: Vec3, material: u32) {
        self.boxes.push(OrientedBox {
            world_from_box: Mat4::IDENTITY,
            box_from_world: Mat4::IDENTITY,
            mins,
            material,
            maxs,
            _pad: 0,
        });
    }

    /// A box with corners `mins`, `maxs` in its own space, rotated by `degrees` and moved to `position`.
    pub fn oriented_box(&mut self, mins: Vec3, maxs: Vec3, position: Vec3, degrees: Vec3, material: u32) {
        let (world_from_box, box_from_world) = placement(position, degrees);
        self.boxes.push(OrientedBox {
            world_from_box,
            box_from_world,
            mins,
            material,
            maxs,
            _pad: 0,
        });
    }

    /// A width x depth rectangle, rotated by `degrees` and centred at `position`.
    pub fn plane(&mut self, position: Vec3, degrees: Vec3, width: f32, depth: f32, material: u32) {
        let (world_from_plane, plane_from_world) = placement(position, degrees);
        self.planes.push(Plane {
            world_from_plane,
            plane_from_world,
            width,
            depth,
            material,
            _pad: 0,
        });
    }

    /// The room around everything, from -half to half on each axis.
    pub fn room(&mut self, half: f32, material: u32) {
        self.room = Some(Room {
            mins: Vec3::splat(-half),
            material,
            maxs: Vec3::splat(half),
            _pad: 0,
        });
    }

    /// Whether `other` has these objects and materials to the bit, and so the same prelude
    /// ([`crate::generated::objects`]); the camera and the light may differ.
    pub fn same_objects(&self, other: &Scene) -> bool {
        use bytemuck::{bytes_of, cast_slice};
        let same = |a: &[u8], b: &[u8]| a == b;
        same(cast_slice(&self.materials), cast_slice(&other.materials))
            && same(cast_slice(&self.spheres), cast_slice(&other.spheres))
            && same(cast_slice(&self.boxes), cast_slice(&other.boxes))
            && same(cast_slice(&self.planes), cast_slice(&other.planes))
            && match (&self.room, &other.room) {
                (Some(a), Some(b)) => bytes_of(a) == bytes_of(b),
                (a, b) => a.is_none() && b.is_none(),
            }
    }

    /// How many of each object the shader holds (what fits).
    pub fn counts(&self) -> ObjectCounts {
        let n = |len: usize, max: usize| len.min(max) as u32;
        ObjectCounts {
            spheres: n(self.spheres.len(), MAX_SPHERES),
            boxes: n(self.boxes.len(), MAX_BOXES),
            planes: n(self.planes.len(), MAX_PLANES),
            room: self.room.is_some(),
        }
    }

    /// The most secondary rays one hit can spawn, over the materials in use.
    pub fn branching(&self) -> u32 {
        self.materials.iter().map(Material::branching).max().unwrap_or(0)
    }

    /// Checks the capacities; a stage's scene that breaks them is a bug, caught by the tests.
    pub fn check(&self) -> Result<(), String> {
        let over = |what: &str, n: usize, max: usize| {
            if n > max {
                Err(format!(
                    "the scene has {n} {what}, more than the {max} a scene may hold"
                ))
            } else {
                Ok(())
            }
        };
        over("materials", self.materials.len(), MAX_MATERIALS)?;
        over("spheres", self.spheres.len(), MAX_SPHERES)?;
        over("boxes", self.boxes.len(), MAX_BOXES)?;
        over("planes", self.planes.len(), MAX_PLANES)?;
        let used = self
            .spheres
            .iter()
            .map(|s| s.material)
            .chain(self.boxes.iter().map(|b| b.material))
            .chain(self.planes.iter().map(|p| p.material))
            .chain(self.room.iter().map(|r| r.material));
        for m in used {
            if m as usize >= self.materials.len() {
                return Err(format!("an object uses material {m}, which the scene does not define"));
            }
        }
        // texture.wgsl samples for any pattern but colour and checker; the reference knows only
        // these four.
        if let Some(m) = self.materials.iter().find(|m| m.pattern > PATTERN_ROOM_FACES) {
            return Err(format!("a material has pattern {}, which no shader knows", m.pattern));
        }
        Ok(())
    }

    /// The uniform for one render. Call [`Scene::check`] first.
    pub fn uniform(&self, params: RenderParams) -> SceneUniform {
        SceneUniform {
            camera: self.camera,
            light: self.light,
            params,
        }
    }
}
