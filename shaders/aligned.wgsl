// Axis-aligned boxes: the slab test straight in world space (Program 16.2).

// `hit_boxes`, one call of the function below per object, is generated (docs/speed.md, rule 7).
fn hit_box(r: Ray, i: u32, best: ptr<function, Hit>) {
    let b = boxes[i];
    let s = slab_t(r, b.mins, b.maxs);
    if s.t < 0.0 || s.t >= (*best).t {
        return;
    }
    let p = slab_point(r, s, b.mins, b.maxs);
    let uv = box_uv(p.p, b.mins, b.maxs, s.axis);
    *best = Hit(s.t, p.p, slab_normal(s, r.dir), uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, p.err);
}
