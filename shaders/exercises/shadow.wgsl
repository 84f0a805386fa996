// Stage 4's exercise: the shadow ray (Program 16.4). Write `light_visible` below; the check
// says "matches the lecture's image" when your shadows are the lecture's.

// The lecture: send a ray from the hit point towards the light, started 0.01 along the normal
// off the surface (`offset_origin(h, h.n, 0.01)`) so that it does not hit the surface it
// starts on. The point is lit when that ray hits nothing (`closest_hit(ray).object < 0`) or
// hits something no nearer than the light.
fn light_visible(h: Hit) -> bool {
    return true;
}
