//! Stage 9's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const IN_RAY: &str = "let in_ray = Ray(offset_origin(h, -h.n, 0.001), bend(r.dir, h.n, m.ior_ratio));";
const OUT_RAY: &str =
    "let out_ray = Ray(offset_origin(exit, -exit.n, 0.001), bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio));";
const COLOR: &str = "return m.refract * lighting(r, h) * m.refract * lighting(in_ray, exit) * color;";
const SEEN: &str = "    var color = vec3f(0.0);
    if seen.object >= 0 {
        color = shade(out_ray, seen);
    }";
const TOTAL: &str = "    if dot(t, t) == 0.0 {
        return reflect(d, n);
    }
    return normalize(t);";

pub const CASES: &[Case] = &[
    // The refracted rays, in and out.
    wrong(
        "refract",
        "the ray going in starts outside the glass",
        &[(
            IN_RAY,
            "let in_ray = Ray(offset_origin(h, h.n, 0.001), bend(r.dir, h.n, m.ior_ratio));",
        )],
    ),
    wrong(
        "refract",
        "the ray going out starts inside the glass",
        &[(
            OUT_RAY,
            "let out_ray = Ray(offset_origin(exit, exit.n, 0.001), bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio));",
        )],
    ),
    wrong(
        "refract",
        "the ratio not inverted going out",
        &[(
            "bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio)",
            "bend(in_ray.dir, exit.n, m.ior_ratio)",
        )],
    ),
    wrong(
        "refract",
        "the two ratios swapped",
        &[
            ("bend(r.dir, h.n, m.ior_ratio)", "bend(r.dir, h.n, 1.0 / m.ior_ratio)"),
            (
                "bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio)",
                "bend(in_ray.dir, exit.n, m.ior_ratio)",
            ),
        ],
    ),
    wrong(
        "refract",
        "the ray going in bent about -n",
        &[("bend(r.dir, h.n, m.ior_ratio)", "bend(r.dir, -h.n, m.ior_ratio)")],
    ),
    wrong(
        "refract",
        "the ray going out bent about -n",
        &[("bend(in_ray.dir, exit.n,", "bend(in_ray.dir, -exit.n,")],
    ),
    wrong(
        "refract",
        "the ray going out bends the first ray's direction",
        &[("bend(in_ray.dir, exit.n,", "bend(r.dir, exit.n,")],
    ),
    wrong(
        "refract",
        "the exit's lighting left out",
        &[(COLOR, "return m.refract * lighting(r, h) * m.refract * color;")],
    ),
    wrong(
        "refract",
        "the entry's lighting left out",
        &[(COLOR, "return m.refract * m.refract * lighting(in_ray, exit) * color;")],
    ),
    wrong(
        "refract",
        "one interface's weight left out",
        &[(
            COLOR,
            "return m.refract * lighting(r, h) * lighting(in_ray, exit) * color;",
        )],
    ),
    wrong(
        "refract",
        "what the ray going out sees, unlit",
        &[("color = shade(out_ray, seen);", "color = albedo(seen);")],
    ),
    wrong(
        "refract",
        "a miss going out is white",
        &[("var color = vec3f(0.0);", "var color = vec3f(1.0);")],
    )
    .saying("inside the sphere"),
    wrong(
        "refract",
        "a miss going out is shaded",
        &[(SEEN, "    let color = shade(out_ray, seen);")],
    )
    .saying("inside the sphere"),
    wrong(
        "refract",
        "the two misses' colours swapped",
        &[
            ("return vec3f(1.0);", "return vec3f(0.0);"),
            ("var color = vec3f(0.0);", "var color = vec3f(1.0);"),
        ],
    )
    .saying("inside the sphere"),
    wrong(
        "refract",
        "every material bends light (the test of m.refract left out)",
        &[(
            "    if m.refract == 0.0 {
        return shade(r, h);
    }
",
            "",
        )],
    ),
    wrong(
        "refract",
        "refract for bend: total internal reflection traced as a zero direction",
        &[
            ("bend(r.dir, h.n, m.ior_ratio)", "refract(r.dir, h.n, m.ior_ratio)"),
            (
                "bend(in_ray.dir, exit.n, 1.0 / m.ior_ratio)",
                "refract(in_ray.dir, exit.n, 1.0 / m.ior_ratio)",
            ),
        ],
    ),
    wrong(
        "refract",
        "the exit lit as seen along the first ray",
        &[("lighting(in_ray, exit)", "lighting(r, exit)")],
    )
    .saying("the light inside the glass"),
    wrong(
        "refract",
        "what the ray going out sees, shaded as seen along the first ray",
        &[("color = shade(out_ray, seen);", "color = shade(r, seen);")],
    )
    .saying("the light behind the glass"),
    wrong(
        "refract",
        "the miss inside the glass black, not the lecture's white",
        &[("return vec3f(1.0);", "return vec3f(0.0);")],
    )
    .saying("the room taken away"),
    wrong(
        "refract",
        "no test for a miss inside the glass",
        &[("    if exit.object < 0 {\n        return vec3f(1.0);\n    }\n", "")],
    )
    .saying("the room taken away"),
    wrong(
        "refract",
        "the ray going in found with closest_hit, not traced",
        &[("let exit = trace(in_ray);", "let exit = closest_hit(in_ray);")],
    )
    .saying("your ray tree is not"),
    wrong(
        "refract",
        "the ray going out found with closest_hit, not traced",
        &[("let seen = trace(out_ray);", "let seen = closest_hit(out_ray);")],
    )
    .saying("your ray tree is not"),
    same(
        "refract",
        "the factors in another order",
        &[(
            COLOR,
            "return m.refract * m.refract * lighting(r, h) * lighting(in_ray, exit) * color;",
        )],
    ),
    same(
        "refract",
        "a select for the miss going out",
        &[(
            SEEN,
            "    let color = select(vec3f(0.0), shade(out_ray, seen), seen.object >= 0);",
        )],
    ),
    same(
        "refract",
        "an early return for the miss going out",
        &[
            (SEEN, "    if seen.object < 0 {\n        return vec3f(0.0);\n    }"),
            (
                COLOR,
                "return m.refract * lighting(r, h) * m.refract * lighting(in_ray, exit) * shade(out_ray, seen);",
            ),
        ],
    ),
    same(
        "refract",
        "the leaving ratio and the inward side named first",
        &[
            (
                IN_RAY,
                "let inward = -h.n;\n    let in_ray = Ray(offset_origin(h, inward, 0.001), bend(r.dir, h.n, m.ior_ratio));",
            ),
            (
                OUT_RAY,
                "let leaving = 1.0 / m.ior_ratio;\n    let out_ray = Ray(offset_origin(exit, -exit.n, 0.001), bend(in_ray.dir, exit.n, leaving));",
            ),
        ],
    ),
    same(
        "refract",
        "the miss's test written == -1",
        &[("if exit.object < 0 {", "if exit.object == -1 {")],
    ),
    // Total internal reflection.
    wrong(
        "tir",
        "total internal reflection left out: the zero vector normalised",
        &[(TOTAL, "    return normalize(t);")],
    )
    .saying("inside the sphere"),
    wrong(
        "tir",
        "total internal reflection left out: the zero vector returned",
        &[(TOTAL, "    return t;")],
    )
    .saying("inside the sphere"),
    wrong(
        "tir",
        "under total internal reflection the ray goes straight on",
        &[("return reflect(d, n);", "return d;")],
    )
    .saying("inside the sphere"),
    wrong(
        "tir",
        "the mirrored ray turned back: reflect(-d, n)",
        &[("return reflect(d, n);", "return reflect(-d, n);")],
    )
    .saying("inside the sphere"),
    wrong(
        "tir",
        "reflect's arguments swapped",
        &[("return reflect(d, n);", "return reflect(n, d);")],
    )
    .saying("inside the sphere"),
    wrong(
        "tir",
        "the test the wrong way round: every refracted ray mirrored",
        &[("if dot(t, t) == 0.0 {", "if dot(t, t) != 0.0 {")],
    ),
    wrong(
        "tir",
        "the ratio inverted",
        &[("let t = refract(d, n, ratio);", "let t = refract(d, n, 1.0 / ratio);")],
    ),
    wrong(
        "tir",
        "refracted about -n",
        &[("let t = refract(d, n, ratio);", "let t = refract(d, -n, ratio);")],
    ),
    same(
        "tir",
        "the zero vector found by its length",
        &[("if dot(t, t) == 0.0 {", "if length(t) == 0.0 {")],
    ),
    same(
        "tir",
        "the zero vector found component by component",
        &[("if dot(t, t) == 0.0 {", "if all(t == vec3f(0.0)) {")],
    ),
    same(
        "tir",
        "a select for the if",
        &[(
            TOTAL,
            "    return select(normalize(t), reflect(d, n), dot(t, t) == 0.0);",
        )],
    ),
    same(
        "tir",
        "Snell's law's own test: no real cosine past the critical angle",
        &[(
            TOTAL,
            "    let cos_i = dot(n, d);
    let k = 1.0 - ratio * ratio * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return reflect(d, n);
    }
    return normalize(t);",
        )],
    ),
    same(
        "tir",
        "reflect written out, about -n",
        &[("return reflect(d, n);", "return d - 2.0 * dot(d, -n) * -n;")],
    ),
    same(
        "tir",
        "the refracted direction used as it is (refract keeps unit length)",
        &[("    return normalize(t);\n}", "    return t;\n}")],
    ),
];
