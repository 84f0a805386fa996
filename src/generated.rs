//! The WGSL that Rust writes, the prelude of every ray stage's shader: the constants Rust owns,
//! the scene's objects and the stack's size, and the code whose shape is the machine's rather
//! than the lecture's: the entry point that traces several pixels per invocation, one call per
//! object, one test per material, and the stack's push and pop over constant indices (each
//! written out for this scene and tuning, for the reasons in docs/speed.md). The modules a
//! learner reads state the algorithm; `stage4 --print-shader` prints the prelude before them,
//! and the page shows it beside them.

use bytemuck::Zeroable;
use glam::{Mat4, Vec3};

use crate::scene::*;
use crate::shader::{self, Composed, Features, Module};

/// Pixels each invocation traces, one under the other, unless a tracer is tuned otherwise
/// (docs/speed.md, rule 8); the lecture's is 1.
pub const ROWS_PER_INVOCATION: u32 = 4;

/// The most pixels one invocation traces.
pub const MAX_ROWS_PER_INVOCATION: u32 = 4;

/// Up to this many entries the stack's push and pop are written over every entry with constant
/// indices, which keeps the stack in registers (docs/speed.md, rule 2). Past it they index the
/// array directly: the written-out form grows with the stack, and so does the driver's compile.
pub const REGISTER_STACK: u32 = 16;

/// The whole shader for `modules` tracing `scene`, as the framework's pipelines run it: the
/// prelude, then the modules.
pub fn shader_source(modules: &[Module], scene: &Scene, stack_size: u32) -> Composed {
    shader::compose(&prelude(modules, scene, stack_size, ROWS_PER_INVOCATION), modules)
}

/// What [`shader_source`] puts before `modules`, with the stack sized for `stack_size` waiting
/// rays (at least 1, since WGSL has no empty arrays) and an entry point that traces `rows`
/// pixels per invocation. Each generated function is written only where the modules it calls
/// are in the list.
pub fn prelude(modules: &[Module], scene: &Scene, stack_size: u32, rows: u32) -> String {
    scene_prelude(modules, scene, rows) + &stack_prelude(modules, stack_size)
}

/// The part of the prelude that depends on the scene and the tuning, not on the depth.
pub fn scene_prelude(modules: &[Module], scene: &Scene, rows: u32) -> String {
    let has = |name: &str| modules.iter().any(|m| m.name == name);
    let mut wgsl = wgsl_constants() + &objects(scene);
    let c = scene.counts();
    if has("scene") {
        wgsl += &material_choice(scene.materials.len().min(MAX_MATERIALS) as u32);
    }
    if has("sphere") {
        wgsl += &per_object_calls(modules, "hit_spheres", "hit_sphere", c.spheres);
    }
    if has("aligned") || has("oriented") {
        wgsl += &per_object_calls(modules, "hit_boxes", "hit_box", c.boxes);
    }
    if has("plane") {
        wgsl += &per_object_calls(modules, "hit_planes", "hit_plane", c.planes);
    }
    if has("main") {
        wgsl += &entry_point(rows);
    }
    wgsl
}

/// The part of the prelude that depends on the depth: the stack's size (at least 1, since WGSL
/// has no empty arrays), and its push and pop where the modules have a stack.
pub fn stack_prelude(modules: &[Module], stack_size: u32) -> String {
    let stack_size = stack_size.max(1);
    let mut wgsl =
        format!("\n// The ray stack's size, from the scene and the depth.\nconst STACK_SIZE: u32 = {stack_size}u;\n");
    if modules.iter().any(|m| m.name == "stack") {
        wgsl += &push_and_pop(stack_size);
    }
    wgsl
}

/// `material(i)`, a hit's material: one test per material the scene holds rather than
/// `materials[i]`, for a constant array indexed by a value that differs from pixel to pixel is
/// copied whole into every invocation (docs/speed.md, rule 9).
fn material_choice(materials: u32) -> String {
    let mut wgsl = String::from(
        "\n// A hit's material: one test per material of the scene (docs/speed.md, rule 9).\nfn material(i: u32) -> Material {\n    var m = materials[0];\n",
    );
    for k in 1..materials {
        wgsl += &format!("    if i == {k}u {{\n        m = materials[{k}];\n    }}\n");
    }
    wgsl + "    return m;\n}\n"
}

/// `all(r, best)`: one call of `one(r, k, best)` per object of the scene, rather than a loop,
/// which a WGSL `for` becomes on OpenGL, where Mesa keeps it and reads the objects from memory
/// (docs/speed.md, rule 7). Where a module has `one`'s robust twin, `{one}_robust`, the robust
/// method calls it instead: `all` switches to `{all}_robust` in its first line.
fn per_object_calls(modules: &[Module], all: &str, one: &str, count: u32) -> String {
    let each = |name: &str| -> String { (0..count).map(|k| format!("    {name}(r, {k}u, best);\n")).collect() };
    let twin = format!("{one}_robust");
    let has_twin = modules.iter().any(|m| m.source.contains(&format!("fn {twin}(")));
    let mut wgsl = format!(
        "\n// One call per object of the scene (docs/speed.md, rule 7).\nfn {all}(r: Ray, best: ptr<function, Hit>) {{\n"
    );
    if has_twin {
        wgsl += &format!("    if ROBUST {{ {all}_robust(r, best); return; }}\n");
    }
    wgsl += &each(one);
    wgsl += "}\n";
    if has_twin {
        wgsl += &format!(
            "\nfn {all}_robust(r: Ray, best: ptr<function, Hit>) {{\n{}}}\n",
            each(&twin)
        );
    }
    wgsl
}

/// The ray stack's `push` and `pop` (its array and top are `stack.wgsl`'s): over every entry
/// with constant indices up to [`REGISTER_STACK`] entries, directly indexed past it.
fn push_and_pop(stack_size: u32) -> String {
    let mut wgsl = String::from(
        "\n// stack[top] = p, then top + 1; and top - 1, then stack[top]: with a constant index for each\n// entry, which keeps the stack in registers (docs/speed.md, rule 2).\nfn push(p: Pending) {\n",
    );
    if stack_size <= REGISTER_STACK {
        for k in 0..stack_size {
            wgsl += &format!("    if top == {k}u {{\n        stack[{k}] = p;\n    }}\n");
        }
    } else {
        wgsl += "    stack[top] = p;\n";
    }
    wgsl += "    top += 1u;\n}\n\nfn pop() -> Pending {\n    top -= 1u;\n";
    if stack_size <= REGISTER_STACK {
        wgsl += "    var p = stack[0];\n";
        for k in 1..stack_size {
            wgsl += &format!("    if top == {k}u {{\n        p = stack[{k}];\n    }}\n");
        }
        wgsl += "    return p;\n}\n";
    } else {
        wgsl += "    return stack[top];\n}\n";
    }
    wgsl
}

/// The compute entry point: each invocation traces `rows` pixels of one column, one under the
/// other, each with `main.wgsl`'s `trace_pixel`, written out rather than looped (docs/speed.md,
/// rules 1 and 8). A long render goes in bands of rows, each dispatch from `params.first_row`
/// (`BANDED`); other renders leave the offset out of their pipeline.
fn entry_point(rows: u32) -> String {
    let mut wgsl = format!(
        "
// The entry point: {rows} pixel(s) of one column per invocation (docs/speed.md, rules 1 and 8).
override WORKGROUP_X: u32 = 64u;
override WORKGROUP_Y: u32 = 4u;
// On for the pipeline that traces the bands of a long render after its first.
override BANDED: bool = false;

@compute @workgroup_size(WORKGROUP_X, WORKGROUP_Y)
fn main(@builtin(global_invocation_id) id: vec3u) {{
    copy_scene();
    let size = textureDimensions(output);
    var first = vec2u(id.x, id.y * {rows}u);
    if BANDED {{
        first.y += params.first_row;
    }}
    trace_pixel(first, size);
"
    );
    for k in 1..rows {
        wgsl += &format!("    trace_pixel(first + vec2u(0u, {k}u), size);\n");
    }
    wgsl + "}\n"
}

/// The stack entries a render `max_depth` deep needs with `features`: the most rays the
/// depth-first walk of a ray tree that deep ever leaves waiting while it traces another (one
/// child of a hit is traced next, and each of the at most `max_depth - 1` levels above leaves
/// at most `branching - 1` siblings waiting); 1 for stages without a stack.
pub fn stack_size(features: Features, scene: &Scene, max_depth: u32) -> u32 {
    if features.stack {
        max_depth.saturating_sub(1) * scene.branching().saturating_sub(1)
    } else {
        1
    }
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
        ("LAYER_SIZE", crate::assets::LAYER_SIZE),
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
/// shader written for this one scene. `spheres`, `boxes`, `planes` and `room`, with their
/// counts `SPHERES`, `BOXES`, `PLANES` and `ROOM` (`room.wgsl` reads `ROOM`; the calls for the
/// others are written out per object, [`prelude`]), and `materials` (all `MAX_MATERIALS`, zero
/// past the scene's) with their count `MATERIALS`, which the generated `material(i)` chooses
/// from. A scene with other objects or materials is another shader; the camera, the light and
/// the render's parameters stay in the uniform.
pub fn objects(scene: &Scene) -> String {
    let c = scene.counts();
    let mut wgsl = String::from("// The scene's objects, from the stage's scene (src/generated.rs).\n");
    wgsl += &format!(
        "const SPHERES: u32 = {}u;\nconst BOXES: u32 = {}u;\nconst PLANES: u32 = {}u;\nconst ROOM: bool = {};\n",
        c.spheres, c.boxes, c.planes, c.room
    );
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
    wgsl + &geometry(scene)
}

/// The objects' part of [`objects`]: where the spheres, boxes, planes and room are, the text
/// that moving the scene changes (`raystages::placement`).
pub fn geometry(scene: &Scene) -> String {
    let c = scene.counts();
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
    let mut wgsl = wgsl_array("spheres", "Sphere", spheres);
    wgsl += &wgsl_array("boxes", "OrientedBox", boxes);
    wgsl += &wgsl_array("planes", "Plane", planes);
    wgsl += &match scene.room {
        Some(r) => format!(
            "const room = Room({}, {}u, {}, 0u);\n",
            wgsl_vec3(r.mins),
            r.material,
            wgsl_vec3(r.maxs)
        ),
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
/// arrays, so no objects is one zeroed entry, which no generated call reads.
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
