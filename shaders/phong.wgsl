// ADS (Phong) lighting (Program 16.3): one point light, no attenuation.

// The lighting factor at a hit, which the surface's colour is multiplied by.
fn lighting(r: Ray, h: Hit) -> vec3f {
    let m = material(h.material);
    var ads = light.global_ambient + light.ambient * m.ambient;
    if light_visible(h) {
        let to_light = normalize(light.position - h.p);
        let mirrored = reflect(-to_light, h.n);
        let cos_theta = dot(to_light, h.n);
        let cos_phi = dot(-r.dir, mirrored);
        ads += light.diffuse * m.diffuse * max(cos_theta, 0.0);
        // pow(0, s) is 0 for s > 0, and no material's shininess is 0 (docs/stage3.md).
        ads += light.specular * m.specular * pow(max(cos_phi, 0.0), m.shininess);
    }
    return vec3f(ads);
}
