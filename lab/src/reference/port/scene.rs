//! Ports scene.wgsl: the uniform's structs and the prelude's materials, in `T`.

use raystages::scene;

use crate::reference::real::{M4, Real, V3};

pub(super) struct Light<T> {
    pub(super) position: V3<T>,
    pub(super) ambient: T,
    pub(super) diffuse: T,
    pub(super) specular: T,
    pub(super) global_ambient: T,
}

pub(super) struct Material<T> {
    pub(super) color: V3<T>,
    pub(super) texture: i32,
    pub(super) ambient: T,
    pub(super) diffuse: T,
    pub(super) specular: T,
    pub(super) shininess: T,
    pub(super) base: T,
    pub(super) reflect: T,
    pub(super) refract: T,
    pub(super) ior_ratio: T,
    pub(super) pattern: u32,
    pub(super) unlit: u32,
}

pub(super) struct Sphere<T> {
    pub(super) center: V3<T>,
    pub(super) radius: T,
    pub(super) material: u32,
}

pub(super) struct OrientedBox<T> {
    pub(super) world_from_box: M4<T>,
    pub(super) box_from_world: M4<T>,
    pub(super) mins: V3<T>,
    pub(super) maxs: V3<T>,
    pub(super) material: u32,
}

pub(super) struct Plane<T> {
    pub(super) world_from_plane: M4<T>,
    pub(super) plane_from_world: M4<T>,
    pub(super) width: T,
    pub(super) depth: T,
    pub(super) material: u32,
}

pub(super) struct Room<T> {
    pub(super) mins: V3<T>,
    pub(super) maxs: V3<T>,
    pub(super) material: u32,
}

pub(super) fn material<T: Real>(m: &scene::Material) -> Material<T> {
    let f = T::of_f32;
    Material {
        color: V3::from_vec3(m.color),
        texture: m.texture,
        ambient: f(m.ambient),
        diffuse: f(m.diffuse),
        specular: f(m.specular),
        shininess: f(m.shininess),
        base: f(m.base),
        reflect: f(m.reflect),
        refract: f(m.refract),
        ior_ratio: f(m.ior_ratio),
        pattern: m.pattern,
        unlit: m.unlit,
    }
}
