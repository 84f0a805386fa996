// Stage 3's exercise: the ADS terms (Program 16.3). Write `lighting` below; the check says
// "matches the lecture's image" when your lighting is the lecture's.

// The lecture: a sky box's material is unlit (m.unlit != 0u) and gets 1. Otherwise the factor
// is the global ambient light plus the light's ambient times the material's, and, where the
// light is visible (`light_visible(h)`), the diffuse term (the light's diffuse x the
// material's x max(cos theta, 0), theta between the normal and the direction to the light) and
// the specular term (the light's specular x the material's x max(cos phi, 0) to the power of
// the shininess, phi between the direction back to the eye and the light's direction mirrored
// about the normal). The material is `material(h.material)`, the light `light`.
fn lighting(r: Ray, h: Hit) -> vec3f {
    return vec3f(1.0);
}
