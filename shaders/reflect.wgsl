// Reflection (Program 16.9): a mirror shows what one reflected ray sees, times its lighting.

fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    if material(h.material).reflect == 0.0 {
        return shade(r, h);
    }
    // The secondary ray starts just off the surface, on the side the primary ray came from.
    let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));
    let seen = trace(mirror_ray);
    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(mirror_ray, seen);
    }
    return lighting(r, h) * color;
}
