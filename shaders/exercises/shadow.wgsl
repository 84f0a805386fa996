// Stage 4's exercise: the shadow ray (Program 16.4). Write `light_visible` below; the check
// traces the lecture's view, the camera moved, the light moved, from inside the sphere, and the
// light between the sphere and the box.

// Whether the light reaches the hit point h: `lighting` (phong.wgsl) adds the diffuse and
// specular terms only where this is true. The lecture: send a ray from the hit point towards
// the light (`light.position`) and find its closest collision with the same intersection code,
// `closest_hit(ray)` (not `trace`, which counts the image's rays). The point is in shadow when
// that ray hits something nearer than the light. A miss is a Hit whose `object` is -1 (its `t`
// is then T_FAR); a Ray is `Ray(origin, dir)`, and t is a distance only when `dir` is of unit
// length. Start the ray just off the surface, as the book does, 0.01 along the normal `h.n`
// (which faces the side the ray came from): `offset_origin(h, h.n, 0.01)` (ray.wgsl), so that
// it does not hit the surface it starts on.
fn light_visible(h: Hit) -> bool {
    // Given: the robust method (`--method robust`) has its own, `light_visible_robust` below.
    if ROBUST { return light_visible_robust(h); }
    let to_light = light.position - h.p;
    return true;
}
