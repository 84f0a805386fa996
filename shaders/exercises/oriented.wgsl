// Stage 5's exercise: the oriented box (Program 16.5). Write `hit_box` below; the check says
// "matches the lecture's image" when your box is the lecture's.

// The lecture: move the ray into the box's own space with `b.box_from_world` (a point with
// w = 1, the direction with w = 0, not renormalised so that t is the same in both spaces),
// run the slab test there (`slab_t(local, b.mins, b.maxs)`), and if it hits in front of the
// ray and nearer than `(*best).t`, set *best to the hit: the world point on the ray at s.t,
// the box-space normal (`slab_normal`) moved back with the inverse transpose of
// world_from_box, which is box_from_world transposed, and `box_uv` of the box-space point
// (`slab_point`). The Hit's fields: t, p, n, uv, b.material, s.axis,
// OBJECT_BOX + i32(i), s.inside, and vec3f(0.0) for the lecture's error bound.
fn hit_box(r: Ray, i: u32, best: ptr<function, Hit>) {
}
