// Stage 5's second exercise: the normal back to world space. Make the normal `n` in `hit_box`
// below a world-space normal; the check traces the lecture's view, the camera moved, the light
// moved, the box stretched along its own axes (as the lecture places it, and with the light
// moved), and the box stretched and then sheared.

// The rest of `hit_box` is the course's. The lecture: the face's normal, which `slab_normal`
// gives in box space, goes back to world space with the inverse transpose of world_from_box (a
// normal must stay perpendicular to its face, which the box's own transform does not keep
// once the box is stretched); `box_from_world` is that inverse already, and WGSL's
// `transpose(m)` transposes. A normal is a direction (w = 0), and `lighting` needs it of unit
// length. Only the line that makes `n` needs to change.
fn hit_box(r: Ray, i: u32, best: ptr<function, Hit>) {
    let b = boxes[i];
    let local = Ray((b.box_from_world * vec4f(r.origin, 1.0)).xyz, (b.box_from_world * vec4f(r.dir, 0.0)).xyz);
    let s = slab_t(local, b.mins, b.maxs);
    if s.t < 0.0 || s.t >= (*best).t {
        return;
    }
    let p_local = slab_point(local, s, b.mins, b.maxs);
    // Still in box space.
    let n = slab_normal(s, local.dir);
    let uv = box_uv(p_local.p, b.mins, b.maxs, s.axis);
    *best = Hit(s.t, r.origin + s.t * r.dir, n, uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, vec3f(0.0));
}
