// Oriented boxes (Program 16.5): move the ray into box space, run the slab test there, and move
// the normal back. Both transforms come from the CPU; nothing is inverted per pixel.

// `hit_boxes`, one call of the function below per object (of `hit_box_robust` with the robust
// method), is generated (docs/speed.md, rule 7).
fn hit_box(r: Ray, i: u32, best: ptr<function, Hit>) {
    let b = boxes[i];
    // The direction is not renormalised, so t means the same distance in both spaces.
    let local = Ray((b.box_from_world * vec4f(r.origin, 1.0)).xyz, (b.box_from_world * vec4f(r.dir, 0.0)).xyz);
    let s = slab_t(local, b.mins, b.maxs);
    if s.t < 0.0 || s.t >= (*best).t {
        return;
    }
    let p_local = slab_point(local, s, b.mins, b.maxs);
    // Normals go back with the inverse transpose of world_from_box, i.e. box_from_world transposed.
    let n = normalize((transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 0.0)).xyz);
    let uv = box_uv(p_local.p, b.mins, b.maxs, s.axis);
    // The point on the world ray.
    *best = Hit(s.t, r.origin + s.t * r.dir, n, uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, vec3f(0.0));
}

// The robust method's hit_box: the lecture's (its slab test is robust already), with the box-space
// point moved back, with its bound, for the world ray's. Each object is tested once per ray, so a
// hit with this box's id is this call's.
fn hit_box_robust(r: Ray, i: u32, best: ptr<function, Hit>) {
    hit_box(r, i, best);
    if (*best).object != OBJECT_BOX + i32(i) {
        return;
    }
    let b = boxes[i];
    let local = Ray((b.box_from_world * vec4f(r.origin, 1.0)).xyz, (b.box_from_world * vec4f(r.dir, 0.0)).xyz);
    let s = SlabHit((*best).t, (*best).face, (*best).inside);
    let p = to_world(b.world_from_box, b.box_from_world, slab_point(local, s, b.mins, b.maxs));
    (*best).p = p.p;
    (*best).err = p.err;
}
