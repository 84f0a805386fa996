// Rays and hits.

struct Ray {
    origin: vec3f,
    // Unit length for every ray we trace.
    dir: vec3f,
}

struct Hit {
    t: f32,
    p: vec3f,
    // Unit surface normal, facing the side the ray came from.
    n: vec3f,
    uv: vec2f,
    material: u32,
    // Which face of a box or the room was hit (0..5), for per-face textures.
    face: u32,
    // -1 for a miss; otherwise OBJECT_* + the object's index.
    object: i32,
    // The ray started inside the object (so it hit the far side).
    inside: bool,
}

const OBJECT_SPHERE: i32 = 0;
const OBJECT_BOX: i32 = 4;
const OBJECT_PLANE: i32 = 8;
const OBJECT_ROOM: i32 = 12;

// Further than anything in a scene, and finite: lavapipe compiles with fast math, so no inf.
const T_FAR: f32 = 1.0e30;

fn no_hit() -> Hit {
    var h: Hit;
    h.t = T_FAR;
    h.object = -1;
    return h;
}

// Rays of the ray tree (primary and secondary, not shadow rays) traced for this pixel.
var<private> rays_traced: u32 = 0u;

// Trace one ray of the ray tree: the closest hit, counted.
fn trace(r: Ray) -> Hit {
    rays_traced += 1u;
    return closest_hit(r);
}
