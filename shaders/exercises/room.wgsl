// Stage 7's exercise 1: the sky box's faces (Programs 16.7-16.8). Write `room_uv` below; the
// check traces the lecture's view, the camera moved, then the labelled sky in the lecture's view
// and looking back (at face 5), beside the course's, and says where they differ.

// The lecture asks: what is the difference between left and right? q is the room's point
// scaled to 0..1 along each axis, `axis` the axis of the face that was hit (0 x, 1 y, 2 z) and
// `face` the face, named by its inward normal: 0 the -x wall, 1 the +x wall, 2 the floor (-y),
// 3 the ceiling (+y), 4 the -z wall (in front of the lecture's camera), 5 the +z wall (behind
// it). Return where q falls on the face's image as (u, v): u runs from the image's left edge to
// its right, v from its bottom up (as in GL). As in the book, each image is laid so that it
// reads right from OUTSIDE the cube, looking at the face's outer side: a wall's image upright
// (its top towards +y), the floor's with its top towards +z, the ceiling's with its top
// towards -z. Each of u and v is one of q's coordinates, or 1 minus it. From inside, every face
// then reads mirrored: the labelled sky (L in the window, `--sky labelled`) shows which way
// each runs.
fn room_uv(q: vec3f, axis: u32, face: u32) -> vec2f {
    return vec2f(0.0);
}
