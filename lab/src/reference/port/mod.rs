//! The port itself, one file per WGSL module, named like it: each function is named after, and
//! follows, the WGSL function it ports. Where a slot has two modules and the port one function
//! switched by the composition, the file is the fuller module's:
//!
//! | file | ports |
//! |---|---|
//! | `ray.rs`, `scene.rs`, `main.rs`, `camera.rs` | the module of the same name |
//! | `world.rs` | `world.wgsl`, `world_room.wgsl` |
//! | `sphere.rs`, `box.rs`, `plane.rs`, `room.rs` | the module of the same name |
//! | `oriented.rs` | `oriented.wgsl`, `aligned.wgsl` |
//! | `texture.rs` | `texture.wgsl`, `color.wgsl` |
//! | `phong.rs` | `phong.wgsl`, `flat.wgsl` |
//! | `shadow.rs` | `shadow.wgsl`, `unshadowed.wgsl` |
//! | `trace.rs`, `reflect.rs`, `refract.rs`, `stack.rs` | the module of the same name |

mod r#box;
mod camera;
mod main;
mod oriented;
mod phong;
mod plane;
mod ray;
mod reflect;
mod refract;
mod room;
mod scene;
mod shadow;
mod sphere;
mod stack;
mod texture;
mod trace;
mod world;

use image::RgbaImage;
use raystages::scene::{RenderParams, Scene};
use raystages::settings::{SEED, sample_grid};

use self::ray::{Hit, Tally};
use self::scene::{Light, Material, OrientedBox, Plane, Room, Sphere, material};
use super::real::{M4, Real, V3};
use super::{Composition, Method, Options, Walk};

pub(super) use self::camera::camera_ray;
pub(super) use self::ray::Ray;

/// The scene in `T`, as the shader reads its uniform and its prelude's constants, and the
/// render's settings.
pub(super) struct CpuTracer<'a, T> {
    composition: Composition,
    method: Method,
    camera: M4<T>,
    light: Light<T>,
    materials: Vec<Material<T>>,
    spheres: Vec<Sphere<T>>,
    boxes: Vec<OrientedBox<T>>,
    planes: Vec<Plane<T>>,
    room: Option<Room<T>>,
    layers: &'a [RgbaImage],
    /// What the tracer binds when the scene has no images.
    white: RgbaImage,
    max_depth: u32,
    threshold: T,
    /// `STACK_SIZE`, as the tracer prepends it.
    stack_size: usize,
    jitter: Jitter,
}

/// p -> centre + scale (p - centre) + offset: a placement, in `T`.
struct Map<T> {
    centre: V3<T>,
    scale: T,
    offset: V3<T>,
}

impl<T: Real> Map<T> {
    fn point(&self, p: V3<T>) -> V3<T> {
        self.centre + (p - self.centre) * self.scale + self.offset
    }

    /// A rigid [R | t] and its inverse [R^T | -R^T t]: t mapped, the inverse's from it.
    fn rigid(&self, world_from: &mut M4<T>, from_world: &mut M4<T>) {
        let t = self.point(world_from.translation());
        world_from.set_translation(t);
        from_world.set_translation(-from_world.mul(t, T::of(0.0)));
    }
}

/// `SAMPLE_GRID`, and the frame's seed for the jitter.
struct Jitter {
    grid: u32,
    seed: u32,
}

impl<'a, T: Real> CpuTracer<'a, T> {
    pub(super) fn new(
        composition: Composition,
        scene: &Scene,
        layers: &'a [RgbaImage],
        options: &Options,
    ) -> CpuTracer<'a, T> {
        let (o, stack_entries) = (&options.render, options.stack_entries);
        scene.check().unwrap_or_else(|e| panic!("{e}"));
        // Built from the uniform and the objects and materials the shader's prelude holds, so
        // that the reference sees what the shader sees.
        let u = scene.uniform(RenderParams::new(o.max_depth, o.threshold, SEED));
        let counts = scene.counts();
        let l = u.light;
        let tracer = CpuTracer {
            composition,
            method: o.method,
            camera: M4::from_mat4(u.camera.world_from_camera),
            light: Light {
                position: V3::from_vec3(l.position),
                ambient: T::of_f32(l.ambient),
                diffuse: T::of_f32(l.diffuse),
                specular: T::of_f32(l.specular),
                global_ambient: T::of_f32(l.global_ambient),
            },
            materials: scene.materials.iter().map(material).collect(),
            spheres: scene.spheres[..counts.spheres as usize]
                .iter()
                .map(|s| Sphere {
                    center: V3::from_vec3(s.center),
                    radius: T::of_f32(s.radius),
                    material: s.material,
                })
                .collect(),
            boxes: scene.boxes[..counts.boxes as usize]
                .iter()
                .map(|b| OrientedBox {
                    world_from_box: M4::from_mat4(b.world_from_box),
                    box_from_world: M4::from_mat4(b.box_from_world),
                    mins: V3::from_vec3(b.mins),
                    maxs: V3::from_vec3(b.maxs),
                    material: b.material,
                })
                .collect(),
            planes: scene.planes[..counts.planes as usize]
                .iter()
                .map(|p| Plane {
                    world_from_plane: M4::from_mat4(p.world_from_plane),
                    plane_from_world: M4::from_mat4(p.plane_from_world),
                    width: T::of_f32(p.width),
                    depth: T::of_f32(p.depth),
                    material: p.material,
                })
                .collect(),
            room: scene.room.map(|r| Room {
                mins: V3::from_vec3(r.mins),
                maxs: V3::from_vec3(r.maxs),
                material: r.material,
            }),
            layers,
            white: RgbaImage::from_pixel(1, 1, image::Rgba([255; 4])),
            max_depth: o.max_depth,
            threshold: T::of_f32(o.threshold),
            stack_size: match stack_entries {
                Some(entries) => entries,
                None if composition.walk == Walk::Stack => {
                    let stack = raystages::shader::Features {
                        stack: true,
                        ..Default::default()
                    };
                    raystages::generated::stack_size(stack, scene, o.max_depth).max(1) as usize
                }
                None => 1,
            },
            jitter: Jitter {
                grid: sample_grid(o.samples),
                seed: u.params.seed,
            },
        };
        if options.placement.is_home() {
            return tracer;
        }
        let (centre, offset) = options.placement.centre_and_offset(scene);
        tracer.placed(Map {
            centre: V3::from_f64(centre.to_array()),
            scale: T::of(options.placement.scale),
            offset: V3::from_f64(offset.to_array()),
        })
    }

    /// The scene moved by `map` in `T`, object by object as `Scene::placed` moves it.
    fn placed(mut self, map: Map<T>) -> CpuTracer<'a, T> {
        self.camera.set_translation(map.point(self.camera.translation()));
        self.light.position = map.point(self.light.position);
        for s in &mut self.spheres {
            s.center = map.point(s.center);
            s.radius = s.radius * map.scale;
        }
        for b in &mut self.boxes {
            if b.world_from_box.is_identity() {
                (b.mins, b.maxs) = (map.point(b.mins), map.point(b.maxs));
            } else {
                map.rigid(&mut b.world_from_box, &mut b.box_from_world);
                (b.mins, b.maxs) = (b.mins * map.scale, b.maxs * map.scale);
            }
        }
        for p in &mut self.planes {
            map.rigid(&mut p.world_from_plane, &mut p.plane_from_world);
            (p.width, p.depth) = (p.width * map.scale, p.depth * map.scale);
        }
        if let Some(room) = &mut self.room {
            (room.mins, room.maxs) = (map.point(room.mins), map.point(room.maxs));
        }
        self
    }

    fn material(&self, h: &Hit<T>) -> &Material<T> {
        &self.materials[h.material as usize]
    }

    /// The `raytrace` of the walk the composition links.
    fn raytrace(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        match self.composition.walk {
            Walk::Trace => self.raytrace_trace(r, tally),
            Walk::Reflect => self.raytrace_reflect(r, tally),
            Walk::Refract => self.raytrace_refract(r, tally),
            Walk::Stack => self.raytrace_stack(r, tally),
        }
    }
}
