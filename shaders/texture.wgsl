// A surface's colour from an image or a pattern (Program 16.6 onwards).
// Compute shaders have no derivatives, so WGSL allows only an explicit level: GLSL's `texture`
// becomes `textureSampleLevel` at level 0.

// Every image the stage uses, one layer each, all the same size.
@group(0) @binding(2) var textures: texture_2d_array<f32>;
// Bilinear, repeating.
@group(0) @binding(3) var linear_repeat: sampler;

fn albedo(h: Hit) -> vec3f {
    let m = material(h.material);
    if m.pattern == PATTERN_COLOR {
        return m.color;
    }
    if m.pattern == PATTERN_CHECKER {
        // The book's procedural checkerboard: 24 squares across, white where the square's
        // column and row add up to an odd number.
        let cell = floor(24.0 * h.uv);
        return vec3f((cell.x + cell.y) % 2.0);
    }
    // One image, or one per room face, at a single sampling site, as one per pattern is
    // measurably slower (docs/speed.md, rule 4).
    return texel(h.uv, m.texture + select(0, i32(h.face), m.pattern == PATTERN_ROOM_FACES));
}

fn texel(uv: vec2f, layer: i32) -> vec3f {
    // v runs up the image as in GL, while an image's first row is its top.
    return textureSampleLevel(textures, linear_repeat, vec2f(uv.x, 1.0 - uv.y), layer, 0.0).rgb;
}
