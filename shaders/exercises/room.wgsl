// Stage 7's exercise: the sky box's face coordinates (Programs 16.7-16.8). Write `room_uv`
// below; the check says "matches the lecture's image" when every face is the right way round.

// The lecture: q is the room's point scaled to 0..1 along each axis, and `axis` the axis of the
// face that was hit (0 x, 1 y, 2 z). A face's image is laid on it so that, seen from inside,
// face 0 (the -x wall) takes (q.z, q.y), face 1 (1 - q.z, q.y), face 2 (the floor) (q.x, q.z),
// face 3 (the ceiling) (q.x, 1 - q.z), face 4 (the far wall) (1 - q.x, q.y), face 5 (q.x, q.y).
fn room_uv(q: vec3f, axis: u32, face: u32) -> vec2f {
    return vec2f(0.0);
}
