//! The WGSL that Rust writes, the prelude of every ray stage's shader: the constants Rust owns,
//! the scene's objects, and the stack's size. `stage4 --print-shader` prints it before the
//! modules, and the page shows it beside them.

use bytemuck::Zeroable;
use glam::{Mat4, Vec3};

use crate::scene::*;
use crate::shader::{self, Composed, Features, Module};

/// The whole shader for `modules` tracing `scene`: the prelude, then the modules.
pub fn shader_source(modules: &[Module], scene: &Scene, stack_size: u32) -> Composed {
    shader::compose(&prelude(scene, stack_size), modules)
}

/// What [`shader_source`] puts before the modules, with the stack sized for `stack_size`
/// waiting rays (at least 1, since WGSL has no empty arrays).
pub fn prelude(scene: &Scene, stack_size: u32) -> String {
    format!(
        "{}{}// The ray stack's size, from the scene and the depth (src/generated.rs).\nconst STACK_SIZE: u32 = {}u;\n",
        wgsl_constants(),
        objects(scene),
        stack_size.max(1)
    )
}

/// The stack entries a render `max_depth` deep needs with `features` (1 for stages without a
/// stack).
pub fn stack_size(features: Features, scene: &Scene, max_depth: u32) -> u32 {
    if features.stack { scene.stack_size(max_depth) } else { 1 }
}

/// The constants above that the shaders read, as WGSL declarations: the framework prepends them
/// to every ray-stage shader ([`shader_source`]), so that each value is written once.
pub fn wgsl_constants() -> String {
    let mut wgsl = String::from("// The scene's constants, from src/scene.rs.\n");
    for (name, value) in [
        ("MAX_MATERIALS", MAX_MATERIALS as u32),
        ("MAX_SPHERES", MAX_SPHERES as u32),
        ("MAX_BOXES", MAX_BOXES as u32),
        ("MAX_PLANES", MAX_PLANES as u32),
        ("PATTERN_COLOR", PATTERN_COLOR),
        ("PATTERN_TEXTURE", PATTERN_TEXTURE),
        ("PATTERN_CHECKER", PATTERN_CHECKER),
        ("PATTERN_ROOM_FACES", PATTERN_ROOM_FACES),
    ] {
        wgsl += &format!("const {name}: u32 = {value}u;\n");
    }
    for (name, value) in [
        ("OBJECT_SPHERE", OBJECT_SPHERE),
        ("OBJECT_BOX", OBJECT_BOX),
        ("OBJECT_PLANE", OBJECT_PLANE),
        ("OBJECT_ROOM", OBJECT_ROOM),
    ] {
        wgsl += &format!("const {name}: i32 = {value};\n");
    }
    wgsl += &format!("const T_FAR: f32 = {T_FAR:e};\n");
    wgsl
}

/// A scene's objects as WGSL constants, which the framework puts in the shader's prelude: the
/// driver then compiles the values into the code and folds what they make constant (an
/// axis-aligned box's identity transforms, a sphere's squared radius), as it would for a
/// shader written for this one scene. `spheres`, `boxes`, `planes` and `room`, with the
/// counts `SPHERES`, `BOXES`, `PLANES` and `ROOM` that the calls for them stop at, and
/// `materials` (all `MAX_MATERIALS`, zero past the scene's) with their count `MATERIALS`,
/// which `material()` in `ray.wgsl` chooses from. A scene with other objects or materials
/// is another shader; the camera, the light and the frame's knobs stay in the uniform.
pub fn objects(scene: &Scene) -> String {
    let c = scene.counts();
    let mut wgsl = String::from("// The scene's objects, from the stage's scene (src/scene.rs).\n");
    wgsl += &format!(
        "const SPHERES: u32 = {}u;\nconst BOXES: u32 = {}u;\nconst PLANES: u32 = {}u;\nconst ROOM: bool = {};\n",
        c.spheres, c.boxes, c.planes, c.room
    );
    let spheres = scene.spheres[..c.spheres as usize].iter().map(|s| {
        format!(
            "Sphere({}, {}, {}u, 0u, 0u, 0u)",
            wgsl_vec3(s.center),
            wgsl_f32(s.radius),
            s.material
        )
    });
    let boxes = scene.boxes[..c.boxes as usize].iter().map(|b| {
        format!(
            "OrientedBox({}, {}, {}, {}u, {}, 0u)",
            wgsl_mat4(b.world_from_box),
            wgsl_mat4(b.box_from_world),
            wgsl_vec3(b.mins),
            b.material,
            wgsl_vec3(b.maxs)
        )
    });
    let planes = scene.planes[..c.planes as usize].iter().map(|p| {
        format!(
            "Plane({}, {}, {}, {}, {}u, 0u)",
            wgsl_mat4(p.world_from_plane),
            wgsl_mat4(p.plane_from_world),
            wgsl_f32(p.width),
            wgsl_f32(p.depth),
            p.material
        )
    });
    // Every entry of the capacity, so that `material()` may name each; zero past the scene's.
    let unused = Material::zeroed();
    let materials = (0..MAX_MATERIALS).map(|i| {
        let m = scene.materials.get(i).unwrap_or(&unused);
        format!(
            "Material({}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}u, {}u, 0u, 0u)",
            wgsl_vec3(m.color),
            m.texture,
            wgsl_f32(m.ambient),
            wgsl_f32(m.diffuse),
            wgsl_f32(m.specular),
            wgsl_f32(m.shininess),
            wgsl_f32(m.base),
            wgsl_f32(m.reflect),
            wgsl_f32(m.refract),
            wgsl_f32(m.ior_ratio),
            m.pattern,
            m.unlit
        )
    });
    wgsl += &format!(
        "const MATERIALS: u32 = {}u;\n",
        scene.materials.len().min(MAX_MATERIALS)
    );
    wgsl += &wgsl_array("materials", "Material", materials);
    wgsl += &wgsl_array("spheres", "Sphere", spheres);
    wgsl += &wgsl_array("boxes", "OrientedBox", boxes);
    wgsl += &wgsl_array("planes", "Plane", planes);
    wgsl += &match scene.room {
        Some(r) => format!("const room = Room({}, {}u, 0u, 0u);\n", wgsl_f32(r.half), r.material),
        None => "const room = Room();\n".to_string(),
    };
    wgsl
}

/// An f32 as a WGSL literal that names exactly the same value: Rust writes the shortest
/// decimal that reads back as this f32, and the `f` suffix has naga read it as an f32 too.
fn wgsl_f32(x: f32) -> String {
    // WGSL has no literal for inf or NaN, and a scene has neither.
    debug_assert!(x.is_finite(), "a scene value that is not finite: {x}");
    format!("{x:?}f")
}

fn wgsl_vec3(v: Vec3) -> String {
    format!("vec3f({}, {}, {})", wgsl_f32(v.x), wgsl_f32(v.y), wgsl_f32(v.z))
}

fn wgsl_mat4(m: Mat4) -> String {
    let columns: Vec<String> = m.to_cols_array().iter().map(|&x| wgsl_f32(x)).collect();
    format!("mat4x4f({})", columns.join(", "))
}

/// A WGSL array constant of the struct `ty`, one constructor per object; WGSL has no empty
/// arrays, so no objects is one zeroed entry, which the count keeps every call from reading.
fn wgsl_array(name: &str, ty: &str, items: impl IntoIterator<Item = String>) -> String {
    let mut items: Vec<String> = items.into_iter().collect();
    if items.is_empty() {
        items.push(format!("{ty}()"));
    }
    format!(
        "const {name} = array<{ty}, {}>(\n    {},\n);\n",
        items.len(),
        items.join(",\n    ")
    )
}
