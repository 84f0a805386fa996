// Stage 4's second exercise: the robust offset (Physically Based Rendering, 4th ed., section
// 6.8). Write `offset_origin_robust` below, the robust method's `offset_origin`; the check traces
// the lecture's view, then the robust method (`--method robust`): in the lecture's view, with the
// camera moved and the scene 1000 times smaller, 1e5 scene sizes away, with the light moved, and
// from behind with the light moved (the far one and the one from behind traced where the scene
// is, not about its centre as the robust method otherwise traces it, so that the step shows).

// Where a secondary or shadow ray starts with the robust method: just off the surface at h.p,
// towards `side` (the unit normal on the side the new ray leaves from). The lecture's
// `offset_origin` steps a fixed distance: too little far from the origin, where the hit point's
// rounding error outgrows it, and too much for small detail. The robust one steps just past the
// point's own error: `h.err` bounds the rounding error of each coordinate of h.p (0 where a
// coordinate is exact, such as a box face's along its axis). PBR: first move along `side` by
// that bound projected on the normal (each coordinate's bound times |side| there, summed), at
// least MIN_STEP (a normal float, for a point whose bound is 0); then move each coordinate of
// the result one float further towards `side`'s side, so that rounding the sum cannot bring
// it back onto the surface. WGSL has no next-float function, but |x| 2^-23 (1.1920929e-7) is at
// least one ulp of x; MIN_STEP again for a coordinate that is 0.
fn offset_origin_robust(h: Hit, side: vec3f) -> vec3f {
    return h.p + side * 0.01;
}
