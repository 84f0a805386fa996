// Stage 6's exercise: textures (Program 16.6). Write `albedo` below; the check says "matches
// the lecture's image" when your surfaces are the lecture's.

// The lecture: a surface's colour is its material's (`material(h.material)`) colour where the
// pattern is PATTERN_COLOR; for PATTERN_CHECKER, the book's checkerboard of 24 squares across,
// white where the square's column and row add up to an odd number; otherwise the texture's
// colour at the hit's texture coordinates, `texel(h.uv, layer)`, from the material's layer
// (plus the face, `i32(h.face)`, for PATTERN_ROOM_FACES).
fn albedo(h: Hit) -> vec3f {
    return material(h.material).color;
}
