// Oriented boxes (Program 16.5): move the ray into box space, run the slab test there, and move
// the normal back. Both transforms come from the CPU; nothing is inverted per pixel.

// `hit_boxes`, one call of the function below per object, is generated (docs/speed.md, rule 7).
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
    // The lecture's point is on the world ray; the robust one is the box-space point moved
    // back, with its bound.
    var p = Bounded(r.origin + s.t * r.dir, vec3f(0.0));
    if ROBUST {
        p = to_world(b.world_from_box, b.box_from_world, p_local);
    }
    *best = Hit(s.t, p.p, n, uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, p.err);
}
