// Stage 5's exercise: an oriented box (Program 16.5). Write `hit_box` below; the check traces
// the lecture's view, the camera moved, the light moved, the box stretched along its own axes
// and then sheared, stage 6's textured box with the camera moved, and stage 10's clear cubes.

// Box i of the scene, `boxes[i]`: `mins` and `maxs` in its own space, and the two transforms
// made on the CPU: `world_from_box` (the lecture's translation times rotation) and its inverse
// `box_from_world`. The lecture: move the ray's origin and direction into box space with the
// inverse (a point has w = 1, a direction w = 0); compute the hit distance there with the same
// slab test as the axis-aligned box, `slab_t(local_ray, b.mins, b.maxs)`, a SlabHit: `t` (-1
// for a miss), `axis` (the slab that gave t) and `inside`; then the world hit point from the
// world ray's own origin and direction. Do not renormalise the box-space direction: a point on
// both rays at the same t is then the same point. Keep a hit only in front of the ray and
// nearer than the best so far, `(*best).t`; then set `*best` to
// `Hit(t, p, n, uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, vec3f(0.0))`: n is the
// world normal, of unit length: `slab_normal(s, local_dir)` gives the face's normal in box
// space, which goes back with the inverse transpose of world_from_box (in WGSL,
// `transpose(m)`); uv is `box_uv(p_box, b.mins, b.maxs, s.axis)` of the box-space point
// (`slab_point(local_ray, s, b.mins, b.maxs).p`, a `Bounded`). The last field is the robust
// method's error bound, 0 for the lecture's: the robust method (`--method robust`, not checked
// here) runs `hit_box_robust` below, which moves the box-space point back itself.
fn hit_box(r: Ray, i: u32, best: ptr<function, Hit>) {
}
