// Axis-aligned boxes: the slab test straight in world space (Program 16.2).

fn hit_boxes(r: Ray, best: ptr<function, Hit>) {
    for (var i = 0u; i < BOXES; i += 1u) {
        let b = boxes[i];
        let s = slab_t(r, b.mins, b.maxs);
        if s.t < 0.0 || s.t >= (*best).t {
            continue;
        }
        let p = slab_point(r, s, b.mins, b.maxs);
        let uv = box_uv(p.p, b.mins, b.maxs, s.axis);
        *best = Hit(s.t, p.p, slab_normal(s, r.dir), uv, b.material, s.axis, OBJECT_BOX + i32(i), s.inside, p.err);
    }
}
