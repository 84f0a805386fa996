//! Stage 3's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const AMBIENT: &str = "var ads = light.global_ambient + light.ambient * m.ambient;";
const DIFFUSE: &str = "ads += light.diffuse * m.diffuse * max(cos_theta, 0.0);";
const SPECULAR: &str = "ads += light.specular * m.specular * pow(max(cos_phi, 0.0), m.shininess);";

pub const CASES: &[Case] = &[
    // phong: the ambient and diffuse terms
    wrong(
        "phong",
        "the ambient term only where the light is visible",
        &[(
            "var ads = light.global_ambient + light.ambient * m.ambient;\n    if light_visible(h) {",
            "var ads = 0.0;\n    if light_visible(h) {\n        ads += light.global_ambient + light.ambient * m.ambient;",
        )],
    )
    .saying("stage 4's shadows"),
    wrong("phong", "the diffuse term not clamped at 0", &[("max(cos_theta, 0.0)", "cos_theta")]),
    wrong(
        "phong",
        "cos theta from the direction to the light unnormalised",
        &[("let cos_theta = dot(to_light, h.n);", "let cos_theta = dot(light.position - h.p, h.n);")],
    ),
    wrong(
        "phong",
        "cos theta from the light's direction, not the direction to it",
        &[("let cos_theta = dot(to_light, h.n);", "let cos_theta = dot(-to_light, h.n);")],
    ),
    wrong("phong", "the global ambient left out", &[(AMBIENT, "var ads = light.ambient * m.ambient;")]),
    wrong(
        "phong",
        "the material's diffuse left out",
        &[(DIFFUSE, "ads += light.diffuse * max(cos_theta, 0.0);")],
    ),
    wrong(
        "phong",
        "the normal turned round again inside",
        &[("let cos_theta = dot(to_light, h.n);", "let cos_theta = dot(to_light, select(h.n, -h.n, h.inside));")],
    )
    .saying("inside the sphere"),
    wrong(
        "phong",
        "the light's diffuse left out",
        &[(DIFFUSE, "ads += m.diffuse * max(cos_theta, 0.0);")],
    ),
    // The lecture's light and materials share their ambient (0.2) and diffuse (0.7) terms, so
    // only a light of other terms tells one factor from the other.
    wrong(
        "phong",
        "the material's ambient for the light's",
        &[(AMBIENT, "var ads = light.global_ambient + m.ambient * m.ambient;")],
    )
    .saying("the light's terms changed"),
    wrong(
        "phong",
        "the material's diffuse for the light's",
        &[(DIFFUSE, "ads += m.diffuse * m.diffuse * max(cos_theta, 0.0);")],
    )
    .saying("the light's terms changed"),
    same(
        "phong",
        "the material's factors first",
        &[(DIFFUSE, "ads += m.diffuse * light.diffuse * max(0.0, cos_theta);")],
    ),
    same(
        "phong",
        "an if for the max",
        &[(DIFFUSE, "if cos_theta > 0.0 {\n            ads += light.diffuse * m.diffuse * cos_theta;\n        }")],
    ),
    same(
        "phong",
        "the ambient term added last",
        &[
            (AMBIENT, "var ads = 0.0;"),
            (
                "return vec3f(ads);",
                "return vec3f(ads + light.global_ambient + light.ambient * m.ambient);",
            ),
        ],
    ),
    // specular
    wrong(
        "specular",
        "the reflection's sign",
        &[("reflect(-to_light, h.n)", "reflect(to_light, h.n)")],
    ),
    wrong("specular", "r.dir for -r.dir", &[("dot(-r.dir, mirrored)", "dot(r.dir, mirrored)")]),
    wrong(
        "specular",
        "cos phi not clamped before the power",
        &[("pow(max(cos_phi, 0.0), m.shininess)", "pow(cos_phi, m.shininess)")],
    ),
    wrong(
        "specular",
        "the shininess left out",
        &[("pow(max(cos_phi, 0.0), m.shininess)", "max(cos_phi, 0.0)")],
    ),
    wrong(
        "specular",
        "the halfway vector (Blinn's) for the mirrored direction",
        &[("let cos_phi = dot(-r.dir, mirrored);", "let cos_phi = dot(h.n, normalize(to_light - r.dir));")],
    ),
    wrong(
        "specular",
        "the eye against the normal, not the mirrored direction",
        &[("let cos_phi = dot(-r.dir, mirrored);", "let cos_phi = dot(-r.dir, h.n);")],
    ),
    wrong(
        "specular",
        "the specular term outside the light's test",
        &[
            (SPECULAR, ""),
            ("    return vec3f(ads);", "    ads += light.specular * m.specular * pow(max(dot(-r.dir, reflect(-normalize(light.position - h.p), h.n)), 0.0), m.shininess);\n    return vec3f(ads);"),
        ],
    ),
    // The lecture's light and every material have a specular term of 1: only a light of other
    // terms shows the light's left out. The material's left out cannot show: no scene has a
    // material whose specular term is not 1.
    wrong(
        "specular",
        "the light's specular left out",
        &[(SPECULAR, "ads += m.specular * pow(max(cos_phi, 0.0), m.shininess);")],
    )
    .saying("the light's terms changed"),
    wrong(
        "specular",
        "the material's specular for the light's",
        &[(SPECULAR, "ads += m.specular * m.specular * pow(max(cos_phi, 0.0), m.shininess);")],
    )
    .saying("the light's terms changed"),
    same(
        "specular",
        "both directions normalised, as the lecture's code does",
        &[
            ("let mirrored = reflect(-to_light, h.n);", "let mirrored = normalize(reflect(-to_light, h.n));"),
            ("dot(-r.dir, mirrored)", "dot(normalize(-r.dir), mirrored)"),
        ],
    ),
    same(
        "specular",
        "reflect written out",
        &[("let mirrored = reflect(-to_light, h.n);", "let mirrored = 2.0 * dot(h.n, to_light) * h.n - to_light;")],
    ),
    same("specular", "the dot product turned round", &[("dot(-r.dir, mirrored)", "-dot(mirrored, r.dir)")]),
    same(
        "specular",
        "both directions reversed",
        &[("reflect(-to_light, h.n)", "reflect(to_light, h.n)"), ("dot(-r.dir, mirrored)", "dot(r.dir, mirrored)")],
    ),
    same(
        "specular",
        "the factors in another order",
        &[(SPECULAR, "ads += pow(max(cos_phi, 0.0), m.shininess) * m.specular * light.specular;")],
    ),
];
