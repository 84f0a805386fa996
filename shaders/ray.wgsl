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
    // Robust: a bound on the rounding error of each coordinate of p (zero for the lecture's).
    err: vec3f,
}

// A hit's material, of index i, is `material(i)`: the prelude's, generated for the scene's
// materials (docs/speed.md, rule 9).

// A point, and a bound on the rounding error of each of its coordinates.
struct Bounded {
    p: vec3f,
    err: vec3f,
}

// OBJECT_SPHERE, OBJECT_BOX, OBJECT_PLANE, OBJECT_ROOM and T_FAR (further than anything in a
// scene, and finite, for WGSL does not promise inf) are constants of `src/scene.rs`, in the
// prelude.

fn no_hit() -> Hit {
    var h: Hit;
    h.t = T_FAR;
    h.object = -1;
    return h;
}

// The numerical methods: the lecture's (false, the default, so the images match the course) or
// the robust twins beside its functions, `<name>_robust`, chosen per pipeline (`--method robust`)
// by one line, first in the lecture's function or in the generated `hit_spheres` and the like.
override ROBUST: bool = false;

// Where a secondary or shadow ray starts: just off the surface at h.p, towards `side` (the unit
// normal on the side the new ray leaves from), a fixed `distance` away, as the lecture steps.
fn offset_origin(h: Hit, side: vec3f, distance: f32) -> vec3f {
    if ROBUST { return offset_origin_robust(h, side); }
    return h.p + side * distance;
}

// The robust method's offset_origin (Physically Based Rendering, 4th ed., section 6.8): a fixed
// step is too little far from the origin and too much for small detail, so step just past the
// point's own error bound, then one float further, so that rounding cannot undo the step.
fn offset_origin_robust(h: Hit, side: vec3f) -> vec3f {
    // A floor far below any scene's scale, but a normal float (WGSL lets a driver flush
    // subnormals to zero), for a face on a coordinate plane (y = 0) has no error to step past.
    let moved = h.p + max(dot(abs(side), h.err), MIN_STEP) * side;
    // |x| 2^-23 is at least one ulp of x, so the sum moves x by at least one float.
    return moved + sign(side) * max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP));
}

const MIN_STEP: f32 = 1.0e-30;

// An upper bound on the relative error of n roundings in a row: pbrt's gamma(n), with the unit
// roundoff 2^-24 of f32.
fn gamma(n: f32) -> f32 {
    return n * 5.9604645e-8 / (1.0 - n * 5.9604645e-8);
}

// A point in an object's own space (with its own error bound) moved to the world, and the bound
// of the result: the propagated error; the transform's own rounding (a product and a sum per
// term); the rounding the next ray meets when `from_world` moves it back, which a robust offset
// must step past too; and the two transforms' disagreement, for they are each other's inverse
// only to within the f32 rounding of their entries.
fn to_world(world_from: mat4x4f, from_world: mat4x4f, local: Bounded) -> Bounded {
    let p = (world_from * vec4f(local.p, 1.0)).xyz;
    let abs_w = mat3x3f(abs(world_from[0].xyz), abs(world_from[1].xyz), abs(world_from[2].xyz));
    let abs_b = mat3x3f(abs(from_world[0].xyz), abs(from_world[1].xyz), abs(from_world[2].xyz));
    let own = abs_w * abs(local.p) + abs(world_from[3].xyz);
    let back = abs_w * (abs_b * abs(p) + abs(from_world[3].xyz));
    let err = (1.0 + gamma(3.0)) * (abs_w * local.err) + gamma(4.0) * (own + back) + gamma(8.0) * own;
    return Bounded(p, err);
}

// Rays of the ray tree (primary and secondary, not shadow rays) traced for this pixel.
var<private> rays_traced: u32 = 0u;

// Trace one ray of the ray tree: the closest hit, counted.
fn trace(r: Ray) -> Hit {
    rays_traced += 1u;
    return closest_hit(r);
}
