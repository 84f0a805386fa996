// Stage 9's exercise: the refracted ray (Program 16.10). Write `raytrace` below; the check says
// "matches the lecture's image" when your glass bends light as the lecture's does.

// The lecture: trace the ray; a miss is black, and a material that does not refract
// (`m.refract == 0.0`) is shaded. Glass bends the ray twice. In: start just inside the surface
// (`offset_origin(h, -h.n, 0.001)`) in the direction `bend(r.dir, h.n, m.ior_ratio)`, and
// trace to the exit (a miss there is white). Out: start just outside the exit
// (`offset_origin(exit, -exit.n, 0.001)`), bent with the inverse ratio about the exit's
// normal, and shade what that ray sees (black for a miss). The colour is
// m.refract x lighting(r, h) x m.refract x lighting(in_ray, exit) x what it sees.
fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    return shade(r, h);
}
