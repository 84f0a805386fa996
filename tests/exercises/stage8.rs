//! Stage 8's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const MIRROR_RAY: &str = "    let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));";
const SEEN: &str = "    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(mirror_ray, seen);
    }";
const MIRROR: &str = "    if material(h.material).reflect == 0.0 {
        return shade(r, h);
    }
    // The secondary ray starts just off the surface, on the side the primary ray came from.
    let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));
    let seen = trace(mirror_ray);
    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(mirror_ray, seen);
    }
    return lighting(r, h) * color;";

pub const CASES: &[Case] = &[
    // The mirror ray.
    wrong(
        "reflect",
        "reflected about the world's up, not the surface's normal",
        &[("reflect(r.dir, h.n)", "reflect(r.dir, vec3f(0.0, 1.0, 0.0))")],
    )
    .saying("the reflective box"),
    wrong(
        "reflect",
        "reflect's arguments swapped",
        &[("reflect(r.dir, h.n)", "reflect(h.n, r.dir)")],
    ),
    wrong(
        "reflect",
        "the direction back to the eye reflected, not the ray's",
        &[("reflect(r.dir, h.n)", "reflect(-r.dir, h.n)")],
    ),
    wrong(
        "reflect",
        "not reflected: the ray goes on as it came",
        &[("reflect(r.dir, h.n)", "r.dir")],
    ),
    wrong(
        "reflect",
        "i + 2 (n.i) n: the formula's sign lost",
        &[("reflect(r.dir, h.n)", "r.dir + 2.0 * dot(h.n, r.dir) * h.n")],
    ),
    wrong(
        "reflect",
        "i - (n.i) n: the formula's 2 left out",
        &[("reflect(r.dir, h.n)", "r.dir - dot(h.n, r.dir) * h.n")],
    ),
    wrong(
        "reflect",
        "started on the wrong side of the surface, inside the box",
        &[("offset_origin(h, h.n, 0.001)", "offset_origin(h, -h.n, 0.001)")],
    ),
    wrong(
        "reflect",
        "no offset: the ray starts on the surface",
        &[("offset_origin(h, h.n, 0.001)", "h.p")],
    ),
    wrong(
        "reflect",
        "the offset back along the first ray, not the normal",
        &[("offset_origin(h, h.n, 0.001)", "offset_origin(h, -r.dir, 0.001)")],
    ),
    wrong(
        "reflect",
        "the shadow ray's offset, 0.01, for the lecture's 0.001",
        &[("offset_origin(h, h.n, 0.001)", "offset_origin(h, h.n, 0.01)")],
    ),
    same(
        "reflect",
        "reflect written out, i - 2 (n.i) n",
        &[("reflect(r.dir, h.n)", "r.dir - 2.0 * dot(h.n, r.dir) * h.n")],
    ),
    same(
        "reflect",
        "reflect about -n, the same mirror",
        &[("reflect(r.dir, h.n)", "reflect(r.dir, -h.n)")],
    ),
    same(
        "reflect",
        "the origin as h.p + 0.001 n",
        &[("offset_origin(h, h.n, 0.001)", "h.p + 0.001 * h.n")],
    ),
    same(
        "reflect",
        "the ray made field by field",
        &[(
            MIRROR_RAY,
            "    var mirror_ray: Ray;
    mirror_ray.dir = reflect(r.dir, h.n);
    mirror_ray.origin = h.p + h.n * 0.001;",
        )],
    ),
    // What the mirror shows.
    wrong(
        "mirror",
        "the mirror's own lighting left out",
        &[("return lighting(r, h) * color;", "return color;")],
    ),
    wrong(
        "mirror",
        "the mirror's lighting added to what it shows, not multiplied",
        &[("return lighting(r, h) * color;", "return lighting(r, h) + color;")],
    ),
    wrong(
        "mirror",
        "the mirror's own shading added to what it shows",
        &[(
            "return lighting(r, h) * color;",
            "return shade(r, h) + lighting(r, h) * color;",
        )],
    ),
    wrong(
        "mirror",
        "the lighting of what it shows for the mirror's own",
        &[(
            "return lighting(r, h) * color;",
            "return lighting(mirror_ray, seen) * color;",
        )],
    ),
    wrong(
        "mirror",
        "the mirror's lighting seen along the mirror ray, not the first",
        &[(
            "return lighting(r, h) * color;",
            "return lighting(mirror_ray, h) * color;",
        )],
    )
    .saying("the light on the right"),
    wrong(
        "mirror",
        "what it shows shaded as seen along the first ray",
        &[("color = shade(mirror_ray, seen);", "color = shade(r, seen);")],
    )
    .saying("the light on the right"),
    wrong(
        "mirror",
        "what it shows not shaded: its colour alone",
        &[("color = shade(mirror_ray, seen);", "color = albedo(seen);")],
    ),
    wrong(
        "mirror",
        "what it shows lit but not coloured",
        &[(
            "color = shade(mirror_ray, seen);",
            "color = lighting(mirror_ray, seen);",
        )],
    ),
    wrong(
        "mirror",
        "the mirror test turned round: everything but the mirror reflects",
        &[("reflect == 0.0", "reflect != 0.0")],
    )
    .saying("the floor"),
    wrong(
        "mirror",
        "no mirror test: every surface a mirror",
        &[("if material(h.material).reflect == 0.0 {", "if false {")],
    ),
    wrong(
        "mirror",
        "the mirror ray found with closest_hit, not traced",
        &[("let seen = trace(mirror_ray);", "let seen = closest_hit(mirror_ray);")],
    )
    .saying("your ray tree is not"),
    wrong(
        "mirror",
        "the first ray found with closest_hit, not traced",
        &[("let h = trace(r);", "let h = closest_hit(r);")],
    )
    .saying("your ray tree is not"),
    wrong(
        "mirror",
        "no test for a miss of the first ray",
        &[("    if h.object < 0 {\n        return vec3f(0.0);\n    }\n", "")],
    )
    .saying("the room taken away"),
    wrong(
        "mirror",
        "a miss of the mirror ray shaded",
        &[(SEEN, "    let color = shade(mirror_ray, seen);")],
    )
    .saying("the room taken away"),
    same(
        "mirror",
        "the miss as a select",
        &[(
            SEEN,
            "    let color = select(vec3f(0.0), shade(mirror_ray, seen), seen.object >= 0);",
        )],
    ),
    same(
        "mirror",
        "the mirror first, its miss returned early, then the others",
        &[(
            MIRROR,
            "    if material(h.material).reflect != 0.0 {
        let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));
        let seen = trace(mirror_ray);
        if seen.object < 0 {
            return vec3f(0.0);
        }
        return lighting(r, h) * shade(mirror_ray, seen);
    }
    return shade(r, h);",
        )],
    ),
    same(
        "mirror",
        "the factors the other way round",
        &[("return lighting(r, h) * color;", "return color * lighting(r, h);")],
    ),
    wrong(
        "mirror",
        "shade written out with the lecture's lighting: the sky box lit in the mirror",
        &[(
            "color = shade(mirror_ray, seen);",
            "color = albedo(seen) * lighting(mirror_ray, seen);",
        )],
    )
    .saying("on the reflective box"),
    same(
        "mirror",
        "shade written out: albedo times its lighting, the sky box's unlit",
        &[(
            "color = shade(mirror_ray, seen);",
            "color = albedo(seen) * lit(mirror_ray, seen);",
        )],
    ),
    same(
        "mirror",
        "a mirror as a reflect weight above zero",
        &[(
            "if material(h.material).reflect == 0.0 {",
            "if !(material(h.material).reflect > 0.0) {",
        )],
    ),
];
