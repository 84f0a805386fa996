// Stage 6's exercise: textures (Program 16.6). Write `albedo` and `texel` below; the check
// traces the lecture's view, the camera moved, the light moved, from inside the sphere, stage
// 7's checkerboard floor and sky box (with the labelled faces), and stage 10's plain room.

// A surface's colour before lighting. The lecture: look up the texture's colour at the hit's
// texture coordinates `h.uv` (each 0 to 1 across the surface). The hit's material is
// `material(h.material)`, whose `pattern` says how: PATTERN_COLOR, its plain `color`;
// PATTERN_TEXTURE, the image of texture layer `texture`; PATTERN_ROOM_FACES, the sky box, one
// image per face, its layers from `texture` on in face order (`h.face`, 0 to 5); and
// PATTERN_CHECKER, the book's procedural checkerboard: 24 squares across each of u and v,
// white where the square's column and row add up to an odd number, black where even. The
// image's colour replaces the material's, which lighting then multiplies.
fn albedo(h: Hit) -> vec3f {
    return material(h.material).color;
}

// Layer `layer`'s colour at texture coordinates uv. GLSL's `texture(sampler, uv)`: compute
// shaders have no derivatives to choose a mip level, so WGSL allows only an explicit one,
// `textureSampleLevel(textures, linear_repeat, coords, layer, 0.0)`, with the array's
// layer. v runs up the image as in GL, while an image's first row is its top (coords y = 0).
fn texel(uv: vec2f, layer: i32) -> vec3f {
    return vec3f(uv, 0.0);
}
