// Shading with a sky box (Programs 16.7-16.8): the sky box is not lit, and shows its image as it
// is; every other surface is lit as before.

fn shade(r: Ray, h: Hit) -> vec3f {
    return lit(r, h) * albedo(h);
}

// The lighting factor at a hit: 1 for an unlit material, such as the sky box's.
fn lit(r: Ray, h: Hit) -> vec3f {
    if material(h.material).unlit != 0u {
        return vec3f(1.0);
    }
    return lighting(r, h);
}
