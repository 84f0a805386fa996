// Stage 10's exercise 1: many rays with an explicit stack (Programs 16.11-16.13). Write
// `raytrace` and `children` below; the check traces the lecture's view, the camera moved, the
// light moved, from inside the glass sphere, the three spheres, and the two cubes.

// The lecture: GLSL (and WGSL) has no recursion, so the ray tree is walked with an explicit
// stack. Every material is linear in what its secondary rays see,
//     colour = lighting x (base x albedo + reflect x seen_reflected + refract x seen_refracted),
// so a ray carries only its weight in the pixel, the product of the factors above it, and each
// hit adds its own share, weight x lighting x m.base x albedo(h), straight to the colour; a miss
// adds nothing. Start from the primary ray, of weight 1 and depth 1, with an empty stack. A hit
// sends on the children that `children` (below) works out. Trace one child next and leave the
// other waiting on the stack; after a ray that sends none on, take the next off the stack, and
// stop when none is waiting.
// What you have: `Pending(ray, weight, depth)`; `push(p)` puts a Pending on top of the stack and
// `pop()` takes the top one off and returns it (a Pending); `top` is how many wait (0: none).
// The stack holds STACK_SIZE, room for the rays left waiting when one child of each hit is
// traced next: push only while `top < STACK_SIZE`. `trace(ray)` gives the closest Hit (`object`
// -1 for a miss), `lit(ray, h)` the lighting factor at h for the ray that hit it (1 on an
// unlit material, such as the sky box's), and
// `children(e, h, m, w)` a `Children`: its `reflected` and `refracted` rays, and whether each
// goes on, `reflects` and `refracts`.
fn raytrace(primary: Ray) -> vec3f {
    stack = array<Pending, STACK_SIZE>();
    top = 0u;
    let h = trace(primary);
    if h.object < 0 {
        return vec3f(0.0);
    }
    let m = material(h.material);
    return lit(primary, h) * m.base * albedo(h);
}

// The children of the ray e's hit h, on material m, with w = e.weight x lit(e.ray, h). A hit
// of a ray less deep than `params.max_depth` sends on a mirror ray, weighted w x m.reflect, and
// where m.refract is not 0 a refracted ray, weighted w x m.refract, each one level deeper, and
// each only if `worth_tracing(its weight)`. The refracted direction is `refract(d, h.n, ratio)`,
// by m.ior_ratio going in and its inverse coming out (`h.inside`: the ray started inside the
// object); under total internal reflection it is the zero vector: no refracted ray then, and its
// share goes to the mirror ray. A child starts 0.001 off the surface on the side it leaves on:
// the mirror ray on the side the ray came from, `offset_origin(h, h.n, 0.001)` (h.n faces that
// side), the refracted ray on the far side, `offset_origin(h, -h.n, 0.001)`. Return
// `Children(reflected, refracted, reflects, refracts)`; a child that does not go on may be any
// Pending.
fn children(e: Pending, h: Hit, m: Material, w: vec3f) -> Children {
    return Children(e, e, false, false);
}
