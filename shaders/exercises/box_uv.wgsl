// Stage 6's second exercise: the box's texture coordinates (Program 16.6). Write `box_uv`
// below; the check traces stage 6's brick box in the lecture's view, with the camera moved, from
// below and behind, and stage 10's ice box, longest along another axis.

// The texture coordinates of the box-space point p on a face of axis `axis` (0, 1, 2: an x, y
// or z face) of the box from `mins` to `maxs`. The lecture: the point's place on the box, from
// mins, in units of the box's longest side (so that the image keeps its proportions: 0 to 1
// along the longest side, less along a shorter one); of that, the two coordinates that run
// across the face, as (u, v): an x face (z, y), a y face (z, x), a z face (y, x).
fn box_uv(p: vec3f, mins: vec3f, maxs: vec3f, axis: u32) -> vec2f {
    return vec2f(0.0);
}
