// Stage 2's exercise 2: the ray and the box, the slab test (Program 16.2). Write `slab_t` and
// `slab_hit` below; the check traces your boxes beside the course's in the lecture's view, then
// lit as in stage 3 (where the face that was hit shows in the shading) with the camera moved and
// from inside the box, then in stage 7's labelled sky box, which every ray sees from inside, and
// says where they differ.

// The lecture: the box is given by two opposite corners, `mins` and `maxs` (the box's own space,
// which for stage 2's axis-aligned boxes is world space). One vector division gives where the
// ray o + t d (`r.origin`, `r.dir`) crosses the three planes through mins, (mins - o) / d, and
// another the three through maxs. For each axis, the smaller of the two is where the ray enters
// that slab and the larger where it leaves it: pass the three entries and the three exits to
// `slab_hit`. (The first line is given: the robust method, `--method robust`, has its own
// `slab_t_robust`, which ends with `slab_hit` too.)
fn slab_t(r: Ray, mins: vec3f, maxs: vec3f) -> SlabHit {
    if ROBUST { return slab_t_robust(r, mins, maxs); }
    return SlabHit(-1.0, 0u, false);
}

// The lecture: the ray is inside the box from t_near, the largest of the three entries `t_min`,
// to t_far, the smallest of the three exits `t_max`. Return a SlabHit (its fields are above):
// t_near >= t_far (the slabs do not overlap) or t_far < 0 (the box is behind the ray) is a miss,
// `SlabHit(-1.0, 0u, false)`. A ray that starts inside (t_near < 0) leaves through the far slab:
// t = t_far, inside = true. Otherwise t = t_near, inside = false. `axis` (0 for x, 1 for y, 2 for
// z) is the slab that gave t: the axis whose entry (from inside, whose exit) equals t.
fn slab_hit(t_min: vec3f, t_max: vec3f) -> SlabHit {
    return SlabHit(-1.0, 0u, false);
}
