// A bounded, two-sided plane (Program 16.8's floor): y = 0 in its own space.

// `hit_planes`, one call of the function below per object (of `hit_plane_robust` with the robust
// method), is generated (docs/speed.md, rule 7).
fn hit_plane(r: Ray, i: u32, best: ptr<function, Hit>) {
    let pl = planes[i];
    let o = (pl.plane_from_world * vec4f(r.origin, 1.0)).xyz;
    let d = (pl.plane_from_world * vec4f(r.dir, 0.0)).xyz;
    // A ray parallel to the plane never crosses it.
    if d.y == 0.0 {
        return;
    }
    let t = -o.y / d.y;
    if t <= 0.0 || t >= (*best).t {
        return;
    }
    let q = o + t * d;
    if abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth {
        return;
    }
    // Two-sided: the normal faces the side the ray came from.
    let n_local = vec3f(0.0, -sign(d.y), 0.0);
    let n = normalize((transpose(pl.plane_from_world) * vec4f(n_local, 0.0)).xyz);
    let extent = max(pl.width, pl.depth);
    let uv = vec2f(q.x + 0.5 * pl.width, q.z + 0.5 * pl.depth) / extent;
    *best = Hit(t, r.origin + t * r.dir, n, uv, pl.material, 0u, OBJECT_PLANE + i32(i), false, vec3f(0.0));
}

// The robust method's hit_plane: not for a ray so nearly parallel that t would overflow, and with
// the point moved back from plane space (on y = 0 exactly, the rest off by four roundings). It
// repeats the lecture's lines: calling hit_plane, then moving its point, is slower (docs/speed.md).
fn hit_plane_robust(r: Ray, i: u32, best: ptr<function, Hit>) {
    let pl = planes[i];
    let o = (pl.plane_from_world * vec4f(r.origin, 1.0)).xyz;
    let d = (pl.plane_from_world * vec4f(r.dir, 0.0)).xyz;
    if abs(d.y) < 1.0e-30 {
        return;
    }
    let t = -o.y / d.y;
    if t <= 0.0 || t >= (*best).t {
        return;
    }
    let q = o + t * d;
    if abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth {
        return;
    }
    let n_local = vec3f(0.0, -sign(d.y), 0.0);
    let n = normalize((transpose(pl.plane_from_world) * vec4f(n_local, 0.0)).xyz);
    let extent = max(pl.width, pl.depth);
    let uv = vec2f(q.x + 0.5 * pl.width, q.z + 0.5 * pl.depth) / extent;
    let local = Bounded(vec3f(q.x, 0.0, q.z), gamma(4.0) * (abs(o) + abs(t * d)) * vec3f(1.0, 0.0, 1.0));
    let p = to_world(pl.world_from_plane, pl.plane_from_world, local);
    *best = Hit(t, p.p, n, uv, pl.material, 0u, OBJECT_PLANE + i32(i), false, p.err);
}
