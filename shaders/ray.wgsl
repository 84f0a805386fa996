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

// OBJECT_SPHERE, OBJECT_BOX, OBJECT_PLANE, OBJECT_ROOM and T_FAR (further than anything in a
// scene, and finite: lavapipe compiles with fast math, so no inf) are constants of
// `framework/scene.rs`, prepended to the shader.

fn no_hit() -> Hit {
    var h: Hit;
    h.t = T_FAR;
    h.object = -1;
    return h;
}

// The numerical methods: the lecture's (false, the default, so the images match the course)
// or the robust ones beside them, chosen per pipeline (`--method robust`).
override ROBUST: bool = false;

// Where a secondary or shadow ray starts: just off the surface at p, towards `side` (the unit
// normal on the side the new ray leaves from). The lecture steps a fixed `distance`, too little
// far from the origin and too much for fine detail; the robust method (Wachter & Binder,
// Ray Tracing Gems ch. 6) steps a fixed number of units in the last place of each coordinate,
// so the offset scales with the point, and a tiny fixed step near zero where ulps vanish.
fn offset_origin(p: vec3f, side: vec3f, distance: f32) -> vec3f {
    if !ROBUST {
        return p + side * distance;
    }
    let ulps = vec3i(256.0 * side);
    let nudged = bitcast<vec3f>(bitcast<vec3i>(p) + select(ulps, -ulps, p < vec3f(0.0)));
    return select(nudged, p + side * (1.0 / 65536.0), abs(p) < vec3f(1.0 / 32.0));
}

// Rays of the ray tree (primary and secondary, not shadow rays) traced for this pixel.
var<private> rays_traced: u32 = 0u;

// Trace one ray of the ray tree: the closest hit, counted.
fn trace(r: Ray) -> Hit {
    rays_traced += 1u;
    return closest_hit(r);
}
