// Stage 7's exercise 2: the floor (Program 16.8). Write `hit_plane` below; the check traces the
// lecture's view, the camera moved, the light moved, the floor from below, and stage 10's deeper
// floor and upright mirrors, beside the course's, and says where they differ.

// Program 16.8: plane i (`let pl = planes[i];`) is the rectangle |x| <= pl.width / 2,
// |z| <= pl.depth / 2 of the plane y = 0 in its own space. Move the ray there with
// `pl.plane_from_world` (the origin with w = 1, the direction with w = 0, not renormalised, so
// that t is the same in both spaces) and find the t where it crosses y = 0. There is no hit
// when the ray runs parallel to the plane (its plane-space direction's y is 0), when t is not
// in front of the ray (t <= 0) or no nearer than `(*best).t`, or when the crossing lies outside
// the rectangle. The floor is seen from both sides: its plane-space normal, straight up or
// straight down, faces the side the ray came from; it goes to the world as a box's does, with
// the inverse transpose of world_from_plane (plane_from_world transposed), normalised. Its uv
// puts the rectangle's corner (-width / 2, -depth / 2) at (0, 0), x along u and z along v, each
// divided by the larger of width and depth, so that the checker's squares come out square. The
// Hit's fields: t, the world point on the ray at t, n, uv, pl.material, face 0u,
// OBJECT_PLANE + i32(i), inside false, and vec3f(0.0) for the lecture's error bound. (The
// robust method, `--method robust`, which the check does not trace, runs `hit_plane_robust`
// below, which moves the plane-space point back to the world itself: it is not asked for here.)
fn hit_plane(r: Ray, i: u32, best: ptr<function, Hit>) {
}
