// Stage 10's exercise 2: the weight cut-off. Write `worth_tracing` below; the check traces the
// lecture's view, from inside the glass sphere, the three spheres, the lecture's view with the
// threshold 0.05 and 0, and the two cubes 12 rays deep, and compares the rays traced too.

// The lecture asks how many rays are needed. A ray's weight is its share in the pixel, one per
// channel: a ray whose every channel's share is at most `params.threshold` (`--threshold`,
// 0.5/255 unless set) cannot change the pixel by much, so it is not traced, and neither is
// anything it would have sent on. Say whether a ray of this weight is worth tracing.
fn worth_tracing(weight: vec3f) -> bool {
    return false;
}
