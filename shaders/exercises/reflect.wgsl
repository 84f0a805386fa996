// Stage 8's exercise 1: the mirror ray (Program 16.9). Write the mirror ray in `raytrace` below;
// the check traces the lecture's view, the camera moved, the light on the right, the light
// moved, the labelled sky looking back and the room taken away, beside the course's, and says
// where they differ.

// The lecture: at a hit, make a new ray, the light reflected off the surface (a secondary
// ray), and see where it goes. It starts 0.001 off the surface, on the side the first ray came
// from, so that it does not hit the surface it starts on: `offset_origin(h, side, 0.001)` is the
// point 0.001 along the unit vector `side` from h.p, and h.n, the unit normal, already faces the
// side the ray came from. Its direction is the first ray's mirrored about the normal: WGSL's
// built-in `reflect(i, n)` gives i - 2 dot(n, i) n for an incoming direction i and a unit n.
// The rest is written: what the mirror ray sees, shaded, times the mirror's own lighting.
fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    if material(h.material).reflect == 0.0 {
        return shade(r, h);
    }
    // Your mirror ray: Ray(origin, direction).
    let mirror_ray = Ray(h.p, r.dir);
    let seen = trace(mirror_ray);
    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(mirror_ray, seen);
    }
    return lighting(r, h) * color;
}
