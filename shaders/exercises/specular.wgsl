// Stage 3's exercise 2: ADS lighting, the specular term (Program 16.3). Add the specular term to
// `lighting` below (the rest is given); the check traces your lighting beside the course's in the
// lecture's view, with the camera moved (and the light's terms changed), with the light moved,
// from inside the sphere and in stage 4's shadows, and says where they differ.

// The lecture: the specular term is the light's specular times the material's times max(cos phi,
// 0) to the power of the material's shininess, phi the angle between the direction back to the
// eye and the direction to the light mirrored about the normal. `r.dir` is unit length and
// points from the eye to the point. WGSL's `reflect(e, n)` mirrors a direction e that arrives
// at the surface: e - 2 dot(n, e) n. Like the diffuse term, it only reaches a point the light
// reaches. The light's fields are position, ambient, diffuse, specular and global_ambient; the
// material's (`m`) ambient, diffuse, specular and shininess.
fn lighting(r: Ray, h: Hit) -> vec3f {
    let m = material(h.material);
    var ads = light.global_ambient + light.ambient * m.ambient;
    if light_visible(h) {
        let to_light = normalize(light.position - h.p);
        let cos_theta = dot(to_light, h.n);
        ads += light.diffuse * m.diffuse * max(cos_theta, 0.0);
    }
    return vec3f(ads);
}
