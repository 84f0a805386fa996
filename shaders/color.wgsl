// A surface's colour: its material's flat colour.

fn albedo(h: Hit) -> vec3f {
    return material(h.material).color;
}
