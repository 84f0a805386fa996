// Stage 8's exercise 2: what the mirror shows (Program 16.9). Write `raytrace` below; the check
// traces the lecture's view, the camera moved, the light on the right, the light moved, the
// labelled sky looking back and the room taken away (where rays miss), beside the course's, and
// says where they differ.

// The lecture: trace the ray (`trace(r)` counts it, then finds the closest hit); a miss is
// black. A hit on a material that does not reflect (`material(h.material).reflect == 0.0`) is
// shaded as before (`shade(r, h)`: its lighting times its colour). A mirror sends the mirror
// ray of the first exercise (given below) and traces it; what that ray hits is shaded as an
// ordinary surface, seen along the mirror ray (black where it hits nothing). The mirror's
// colour is its own lighting at h (`lighting(r, h)`) times the colour the mirror ray sees: the
// box has no colour of its own.
fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    // Given: the first exercise's mirror ray, which only a mirror's hit needs.
    let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));
    return shade(r, h);
}
