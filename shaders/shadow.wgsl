// Shadows (Program 16.4): a point is lit only if nothing lies between it and the light.

fn light_visible(h: Hit) -> bool {
    let to_light = scene.light.position - h.p;
    // The lecture's fixed offset along the normal, so that the ray does not hit its own surface.
    let shadow_ray = Ray(h.p + h.n * 0.01, normalize(to_light));
    let blocker = closest_hit(shadow_ray);
    return blocker.object < 0 || blocker.t >= length(to_light);
}
