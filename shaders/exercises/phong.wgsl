// Stage 3's exercise 1: ADS lighting, the ambient and diffuse terms (Program 16.3). Write
// `lighting` below, all but its specular term, which is the next exercise's: the check turns the
// light's specular term off, and traces your lighting beside the course's in the lecture's view,
// with the camera moved (and the light's terms changed), with the light moved and from inside
// the sphere, then in stage 4's shadows, and says where they differ.

// The lecture's ads_phong_lighting: the factor a hit's colour is multiplied by (`shade` does the
// product), the same for r, g and b, so one f32 returned as a vec3f. It is ambient + diffuse +
// specular. The ambient term, the global ambient light plus the light's ambient times the
// material's, reaches every point. The other two only reach a point the light reaches
// (`light_visible(h)`: always, until stage 4's shadows). The diffuse term is the light's diffuse
// times the material's times max(cos theta, 0), theta the angle between the surface's normal
// `h.n` (unit length, on the side the ray came from) and the direction from the point `h.p` to
// the light (`to_light` below). `light` has position, ambient, diffuse, specular and
// global_ambient; the material `m` has ambient, diffuse, specular and shininess. The specular
// term (with `light.specular`, `m.specular` and `m.shininess`) comes next.
fn lighting(r: Ray, h: Hit) -> vec3f {
    let m = material(h.material);
    return vec3f(0.0);
}
