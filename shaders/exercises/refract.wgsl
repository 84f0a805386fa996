// Stage 9's exercise 1: the refracted rays (Program 16.10). Write `raytrace` below; the check
// traces the lecture's view, the camera moved, the light behind the glass, the light inside the
// glass, and from inside the glass sphere, at its centre and off it, and from its centre with
// the room taken away (where the ray bent at the first surface can miss everything).

// The lecture: refraction through a solid glass sphere takes two secondary rays, one bent as it
// enters the glass and one bent again as it leaves. A miss is black, and a material that does
// not refract is shaded as before (both written below). On glass (`m.refract`, its weight, is
// not 0): the ray going in starts 0.001 inside the surface and is bent by the ratio n1/n2,
// `m.ior_ratio`; trace it to where it leaves (the book returns white if it hits nothing). The ray
// going out starts 0.001 outside that exit and is bent about the exit's normal by the inverse
// ratio, n2/n1; shade what it sees, as seen along it (black if it hits nothing). Each interface
// contributes m.refract x its lighting, for the ray that reached it, so the colour is the two
// interfaces' factors times what the leaving ray sees.
// What you have: `trace(ray)`, which counts the ray (the check compares the rays traced too)
// and gives the closest Hit (`object` -1 for a miss; `p`, the point; `n`, the unit normal, which
// faces the side the ray came from: at an exit reached from inside the glass it faces inwards);
// `Ray(origin, dir)`; `offset_origin(h, side, 0.001)`, the point 0.001 from h.p along the unit
// vector `side`; `bend(d, n, ratio)` (below; exercise 2 writes it), the direction d bent about
// n, or mirrored where no ray gets through; `lighting(ray, h)`, the ADS factor at h for the ray
// that hit it; and `shade(ray, h)`, lighting(ray, h) x h's colour.
fn raytrace(r: Ray) -> vec3f {
    let h = trace(r);
    if h.object < 0 {
        return vec3f(0.0);
    }
    let m = material(h.material);
    if m.refract == 0.0 {
        return shade(r, h);
    }
    // Your two rays, in and out, and the colour.
    return shade(r, h);
}
