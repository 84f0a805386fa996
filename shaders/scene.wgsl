// The scene: its structs, the uniform (`Scene`: the camera, the light and the render's
// parameters) and its copy. Mirrored field for field by `src/scene.rs` (`#[repr(C)]`); a test checks every size and
// offset against naga's layouter, so the two cannot drift apart.

struct Camera {
    // A pinhole at the origin of camera space, looking down -z with the image plane at z = -1.
    world_from_camera: mat4x4f,
}

struct Light {
    position: vec3f,
    ambient: f32,
    diffuse: f32,
    specular: f32,
    global_ambient: f32,
    _pad: f32,
}

// How a surface looks. `pattern`: PATTERN_COLOR, PATTERN_TEXTURE (one layer), PATTERN_CHECKER or
// PATTERN_ROOM_FACES (a layer per face). A hit adds to its pixel the lighting times base x albedo
// + reflect x (what the mirror ray sees) + refract x (what the refracted ray sees).
struct Material {
    color: vec3f,
    texture: i32,
    ambient: f32,
    diffuse: f32,
    specular: f32,
    shininess: f32,
    base: f32,
    reflect: f32,
    refract: f32,
    // Refraction ratio n1/n2 when entering; leaving uses its reciprocal.
    ior_ratio: f32,
    pattern: u32,
    unlit: u32,
    _pad0: u32,
    _pad1: u32,
}

struct Sphere {
    center: vec3f,
    radius: f32,
    material: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

// A box given by its corners in its own space. For an axis-aligned box that space is world space
// and the two transforms are the identity.
struct OrientedBox {
    world_from_box: mat4x4f,
    box_from_world: mat4x4f,
    mins: vec3f,
    material: u32,
    maxs: vec3f,
    _pad: u32,
}

// A rectangle on its own y = 0 plane, |x| <= width/2 and |z| <= depth/2, seen from both sides.
struct Plane {
    world_from_plane: mat4x4f,
    plane_from_world: mat4x4f,
    width: f32,
    depth: f32,
    material: u32,
    _pad: u32,
}

// The room (sky box): a big box around everything, seen from inside.
struct Room {
    mins: vec3f,
    material: u32,
    maxs: vec3f,
    _pad: u32,
}

// Per-render parameters that are not part of the scene.
struct RenderParams {
    max_depth: u32,
    threshold: f32,
    // Seeds the antialiasing jitter.
    seed: u32,
    // The image row of the dispatch's first row: 0 but for a long render traced in bands.
    first_row: u32,
}

// The objects (`spheres`, `boxes`, `planes`, `room`, `materials`, and their counts) are constants
// of the prelude Rust writes from the scene (src/generated.rs), so the driver compiles them into
// the code (docs/speed.md, rule 5); the uniform holds what changes while a stage runs.

struct Scene {
    camera: Camera,
    light: Light,
    params: RenderParams,
}

@group(0) @binding(1) var<uniform> scene: Scene;

// The light and the render's parameters, copied out of the uniform before any branch: lavapipe
// reads a uniform inside a branch lane by lane, and once up front (docs/speed.md, rule 3).
var<private> light: Light;
var<private> params: RenderParams;

fn copy_scene() {
    light = scene.light;
    params = scene.params;
}
