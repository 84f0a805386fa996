// One ray per pixel: the closest hit, shaded; a miss is black.

fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    return shade(r, h);
}
