// Flat shading (Program 16.2): a hit shows its colour, unlit.

fn shade(r: Ray, h: Hit) -> vec3f {
    return albedo(h);
}
