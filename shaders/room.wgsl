// The room, or sky box (Programs 16.7-16.8): a big cube around everything, seen from inside.

fn hit_room(r: Ray, best: ptr<function, Hit>) {
    if !ROOM {
        return;
    }
    let s = slab_t(r, room.mins, room.maxs);
    // From inside, the ray leaves through the far slab; anything else is not a room hit.
    if s.t < 0.0 || !s.inside || s.t >= (*best).t {
        return;
    }
    let p = slab_point(r, s, room.mins, room.maxs);
    // The inward normal, and the face it names: +x -> 0 (the -x wall), -x -> 1, +y -> 2 (floor),
    // -y -> 3 (ceiling), +z -> 4 (the far wall, in front of the camera), -z -> 5.
    let n = slab_normal(s, r.dir);
    let face = 2u * s.axis + select(0u, 1u, n[s.axis] < 0.0);
    let q = (p.p - room.mins) / (room.maxs - room.mins);
    // The face's image ends half a texel inside its edge, where the next face's begins: no
    // wrapping round to its other side there (GL's CLAMP_TO_EDGE). Every texture layer is
    // LAYER_SIZE square (src/assets.rs resizes each image to it).
    let half = vec2f(0.5 / f32(LAYER_SIZE));
    let uv = clamp(room_uv(q, s.axis, face), half, 1.0 - half);
    *best = Hit(s.t, p.p, n, uv, room.material, face, OBJECT_ROOM, true, p.err);
}

// Where on its face the room's point q (0 to 1 along each axis) falls, as the face's image
// runs: face 0 (q.z, q.y), 1 (1 - q.z, q.y), 2 (q.x, q.z), 3 (q.x, 1 - q.z), 4 (1 - q.x, q.y),
// 5 (q.x, q.y); with selects, as the plainer `if` chain is measurably slower (docs/speed.md).
fn room_uv(q: vec3f, axis: u32, face: u32) -> vec2f {
    let u = select(q.z, q.x, axis != 0u);
    let v = select(q.y, q.z, axis == 1u);
    return vec2f(select(u, 1.0 - u, face == 1u || face == 4u), select(v, 1.0 - v, face == 3u));
}
