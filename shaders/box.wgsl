// Ray/box intersection in the box's own space: the lecture's slab test.

struct SlabHit {
    // -1 for a miss.
    t: f32,
    // The axis (0, 1, 2) of the slab that gave t.
    axis: u32,
    inside: bool,
}

// Where the ray crosses the six planes through the corners, as the lecture's vector division
// gives it, sorted per axis into where it enters and where it leaves each slab.
fn slab_t(r: Ray, mins: vec3f, maxs: vec3f) -> SlabHit {
    if ROBUST { return slab_t_robust(r, mins, maxs); }
    let t_mins = (mins - r.origin) / r.dir;
    let t_maxs = (maxs - r.origin) / r.dir;
    let t_min = min(t_mins, t_maxs);
    let t_max = max(t_mins, t_maxs);
    return slab_hit(t_min, t_max);
}

// The ray is inside the box from t_near, the last of the three entries, to t_far, the first of
// the three exits; -1 for a miss.
fn slab_hit(t_min: vec3f, t_max: vec3f) -> SlabHit {
    let t_near = max(max(t_min.x, t_min.y), t_min.z);
    let t_far = min(min(t_max.x, t_max.y), t_max.z);
    if t_near >= t_far || t_far < 0.0 {
        return SlabHit(-1.0, 0u, false);
    }
    // A ray that starts inside the box leaves through the far slab.
    let inside = t_near < 0.0;
    let t = select(t_near, t_far, inside);
    let slabs = select(t_min, t_max, vec3<bool>(inside));
    var axis = 2u;
    if t == slabs.x {
        axis = 0u;
    } else if t == slabs.y {
        axis = 1u;
    }
    return SlabHit(t, axis, inside);
}

// The robust method's slab_t: no division by zero, where the lecture's relies on +-inf, which WGSL
// does not promise. A ray parallel to a slab is inside it for every t, or never. (Vector selects,
// not a loop over the axes: no component indexed by a loop counter, docs/speed.md, rule 2.)
fn slab_t_robust(r: Ray, mins: vec3f, maxs: vec3f) -> SlabHit {
    let parallel = abs(r.dir) < vec3f(1.0e-30);
    if any(parallel & ((r.origin < mins) | (r.origin > maxs))) {
        return SlabHit(-1.0, 0u, false);
    }
    let dir = select(r.dir, vec3f(1.0), parallel);
    let a = (mins - r.origin) / dir;
    let b = (maxs - r.origin) / dir;
    return slab_hit(select(min(a, b), vec3f(-T_FAR), parallel), select(max(a, b), vec3f(T_FAR), parallel));
}

// The hit point of a slab test: o + t d, which is all the lecture's method needs.
fn slab_point(r: Ray, s: SlabHit, mins: vec3f, maxs: vec3f) -> Bounded {
    if ROBUST { return slab_point_robust(r, s, mins, maxs); }
    return Bounded(r.origin + s.t * r.dir, vec3f(0.0));
}

// The robust method's slab_point: the coordinate along the slab's axis exactly on the face's plane
// (the near face's from outside, the far one's from inside), and the other two bounded: t is off
// by two roundings (a difference and a quotient), the point by two more.
fn slab_point_robust(r: Ray, s: SlabHit, mins: vec3f, maxs: vec3f) -> Bounded {
    var p = r.origin + s.t * r.dir;
    var err = gamma(4.0) * (abs(r.origin) + abs(s.t * r.dir));
    p[s.axis] = select(mins, maxs, (r.dir > vec3f(0.0)) == vec3<bool>(s.inside))[s.axis];
    err[s.axis] = 0.0;
    return Bounded(p, err);
}

// The face's normal in box space, facing the ray: against the direction along the slab's axis.
fn slab_normal(s: SlabHit, dir: vec3f) -> vec3f {
    var n = vec3f(0.0);
    n[s.axis] = -sign(dir[s.axis]);
    return n;
}

// The lecture's per-face texture coordinates, from the box-space point.
fn box_uv(p: vec3f, mins: vec3f, maxs: vec3f, axis: u32) -> vec2f {
    let size = maxs - mins;
    let s = (p - mins) / max(max(size.x, size.y), size.z);
    // An x face (s.z, s.y), a y face (s.z, s.x), a z face (s.y, s.x).
    return vec2f(select(s.z, s.y, axis == 2u), select(s.y, s.x, axis != 0u));
}
