// Refraction (Program 16.10): a glass object bends the ray twice, going in and coming out.
// Each interface contributes 2 x its lighting x what its refracted ray sees.

fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    let m = material(h.material);
    if m.refract == 0.0 {
        return shade(r, h);
    }
    // In: bend towards the normal, and start just inside the surface.
    let in_ray = Ray(offset_origin(h, -h.n, 0.001), bend(r.dir, h.n, m.ior_ratio));
    let exit = trace(in_ray);
    // The book's second-level miss is white (it cannot happen inside a closed object, but a
    // ray that grazes the surface can slip out).
    if exit.object < 0 {
        return vec3f(1.0);
    }
    // Out: the exit normal faces inwards, so -n steps outside and the ratio is inverted.
    let out_ray = Ray(offset_origin(exit, -exit.n, 0.001), bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio));
    let seen = trace(out_ray);
    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(out_ray, seen);
    }
    return m.refract * lighting(r, h) * m.refract * lighting(in_ray, exit) * color;
}

// The refracted direction, or the mirrored one under total internal reflection, where `refract`
// returns the zero vector: a zero direction is never traced.
fn bend(d: vec3f, n: vec3f, ratio: f32) -> vec3f {
    let t = refract(d, n, ratio);
    if dot(t, t) == 0.0 {
        return reflect(d, n);
    }
    return normalize(t);
}
