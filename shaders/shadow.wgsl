// Shadows (Program 16.4): a point is lit only if nothing lies between it and the light.

fn light_visible(h: Hit) -> bool {
    let to_light = light.position - h.p;
    // Start just off the surface (the lecture's 0.01 along the normal), so that the ray does not
    // hit the surface it starts on: shadow acne.
    let shadow_ray = Ray(offset_origin(h, h.n, 0.01), normalize(to_light));
    let blocker = closest_hit(shadow_ray);
    return blocker.object < 0 || blocker.t >= length(to_light);
}
