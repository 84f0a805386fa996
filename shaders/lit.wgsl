// Lit shading (Program 16.3): a hit's colour times its lighting (phong.wgsl).

fn shade(r: Ray, h: Hit) -> vec3f {
    return lighting(r, h) * albedo(h);
}
