// Shadows (Program 16.4): a point is lit only if nothing lies between it and the light.

fn light_visible(h: Hit) -> bool {
    if ROBUST { return light_visible_robust(h); }
    let to_light = light.position - h.p;
    // Start just off the surface (the lecture's 0.01 along the normal), so that the ray does not
    // hit the surface it starts on: shadow acne.
    let shadow_ray = Ray(offset_origin(h, h.n, 0.01), normalize(to_light));
    let blocker = closest_hit(shadow_ray);
    return blocker.object < 0 || blocker.t >= length(to_light);
}

// The robust method's light_visible: a face turned away from the light is in its own shadow, for
// a shadow ray started off it within a few ulps of an edge could pass the edge and reach the light.
fn light_visible_robust(h: Hit) -> bool {
    let to_light = light.position - h.p;
    if dot(h.n, to_light) <= 0.0 {
        return false;
    }
    let shadow_ray = Ray(offset_origin(h, h.n, 0.01), normalize(to_light));
    let blocker = closest_hit(shadow_ray);
    return blocker.object < 0 || blocker.t >= length(to_light);
}
