// Stage 8's exercise: the mirror ray (Program 16.9). Write `raytrace` below; the check says
// "matches the lecture's image" when your mirror shows what the lecture's does.

// The lecture: trace the ray (`trace(r)`); a miss is black. A hit on a material that does not
// reflect (`material(h.material).reflect == 0.0`) is shaded (`shade(r, h)`). A mirror sends a
// second ray, started 0.001 off the surface on the side the first came from
// (`offset_origin(h, h.n, 0.001)`), in the mirrored direction (`reflect(r.dir, h.n)`), and
// shows what it sees, shaded (black for a miss), times its own lighting (`lighting(r, h)`).
fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    return shade(r, h);
}
