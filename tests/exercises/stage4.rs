//! Stage 4's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const BOUND_STEP: &str = "    let moved = h.p + max(dot(abs(side), h.err), MIN_STEP) * side;";
const ULP_STEP: &str = "    return moved + sign(side) * max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP));";

pub const CASES: &[Case] = &[
    // The shadow ray.
    wrong(
        "shadow",
        "a blocker's t compared the wrong way",
        &[(">= length(to_light)", "< length(to_light)")],
    ),
    wrong(
        "shadow",
        "no offset: the ray starts on the surface (acne)",
        &[("offset_origin(h, h.n, 0.01)", "h.p")],
    ),
    wrong(
        "shadow",
        "the offset to the wrong side of the surface",
        &[("offset_origin(h, h.n, 0.01)", "offset_origin(h, -h.n, 0.01)")],
    ),
    wrong(
        "shadow",
        "the offset along the light's direction, not the normal",
        &[(
            "offset_origin(h, h.n, 0.01)",
            "offset_origin(h, normalize(to_light), 0.01)",
        )],
    ),
    wrong(
        "shadow",
        "the ray from the light, not towards it",
        &[("normalize(to_light))", "normalize(-to_light))")],
    ),
    wrong(
        "shadow",
        "the direction left unnormalised",
        &[("normalize(to_light))", "to_light)")],
    )
    .saying("the light between the objects"),
    wrong(
        "shadow",
        "any hit shadows, even beyond the light",
        &[(
            "blocker.object < 0 || blocker.t >= length(to_light)",
            "blocker.object < 0",
        )],
    )
    .saying("the light between the objects"),
    wrong(
        "shadow",
        "trace for closest_hit: the shadow ray counted as the ray tree's",
        &[("closest_hit(shadow_ray)", "trace(shadow_ray)")],
    )
    .saying("your ray tree is not"),
    same(
        "shadow",
        "no test of the object: a miss's t is T_FAR",
        &[(
            "blocker.object < 0 || blocker.t >= length(to_light)",
            "blocker.t >= length(to_light)",
        )],
    ),
    same(
        "shadow",
        "the lecture's in_shadow, negated",
        &[(
            "return blocker.object < 0 || blocker.t >= length(to_light);",
            "let in_shadow = blocker.object != -1 && blocker.t < length(to_light);\n    return !in_shadow;",
        )],
    ),
    same(
        "shadow",
        "distance() for length()",
        &[(
            "blocker.t >= length(to_light)",
            "blocker.t >= distance(h.p, light.position)",
        )],
    ),
    same(
        "shadow",
        "to_light / length(to_light) for normalize",
        &[("normalize(to_light))", "to_light / length(to_light))")],
    ),
    // The robust offset.
    wrong(
        "offset",
        "no step at all",
        &[(BOUND_STEP, "    let moved = h.p;"), (ULP_STEP, "    return moved;")],
    ),
    wrong(
        "offset",
        "the lecture's fixed step kept",
        &[
            (BOUND_STEP, "    let moved = h.p + side * 0.01;"),
            (ULP_STEP, "    return moved;"),
        ],
    )
    .saying("1000 times smaller"),
    wrong(
        "offset",
        "no step past the bound, only the ulp",
        &[(BOUND_STEP, "    let moved = h.p;")],
    ),
    wrong("offset", "no ulp step", &[(ULP_STEP, "    return moved;")]),
    wrong(
        "offset",
        "the steps along the wrong side",
        &[
            ("MIN_STEP) * side;", "MIN_STEP) * -side;"),
            ("moved + sign(side)", "moved - sign(side)"),
        ],
    ),
    wrong(
        "offset",
        "the step past the bound along the wrong side",
        &[("MIN_STEP) * side;", "MIN_STEP) * -side;")],
    ),
    wrong(
        "offset",
        "the ulp step towards the surface",
        &[("moved + sign(side)", "moved - sign(side)")],
    ),
    wrong(
        "offset",
        "the ulp step always upwards, not by side's sign",
        &[("moved + sign(side) * max", "moved + max")],
    ),
    wrong(
        "offset",
        "the ulp step scaled by side, not by its sign",
        &[("moved + sign(side) * max", "moved + side * max")],
    ),
    wrong("offset", "half an ulp (2^-24)", &[("1.1920929e-7", "5.9604645e-8")]),
    wrong(
        "offset",
        "the bound projected on side, not on |side|",
        &[("dot(abs(side), h.err)", "dot(side, h.err)")],
    ),
    wrong(
        "offset",
        "at least the lecture's 0.01",
        &[(
            "max(dot(abs(side), h.err), MIN_STEP)",
            "max(dot(abs(side), h.err), 0.01)",
        )],
    )
    .saying("1000 times smaller"),
    wrong(
        "offset",
        "the lecture's fixed step for the step past the bound",
        &[(BOUND_STEP, "    let moved = h.p + side * 0.01;")],
    )
    .saying("1000 times smaller"),
    wrong(
        "offset",
        "no floor for a point whose bound is 0",
        &[
            ("max(dot(abs(side), h.err), MIN_STEP)", "dot(abs(side), h.err)"),
            (
                "max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP))",
                "abs(moved) * 1.1920929e-7",
            ),
        ],
    )
    .saying("from behind"),
    same(
        "offset",
        "the terms in another order",
        &[(
            "h.p + max(dot(abs(side), h.err), MIN_STEP) * side",
            "side * max(MIN_STEP, dot(h.err, abs(side))) + h.p",
        )],
    ),
    same(
        "offset",
        "the projection written out",
        &[(
            "dot(abs(side), h.err)",
            "abs(side.x) * h.err.x + abs(side.y) * h.err.y + abs(side.z) * h.err.z",
        )],
    ),
    same("offset", "2^-23 as exp2(-23.0)", &[("1.1920929e-7", "exp2(-23.0)")]),
    same(
        "offset",
        "one floor: the ulp step's covers a zero bound",
        &[("max(dot(abs(side), h.err), MIN_STEP)", "dot(abs(side), h.err)")],
    ),
    same(
        "offset",
        "the ulp step named first",
        &[(
            ULP_STEP,
            "    let ulp = max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP));\n    return moved + sign(side) * ulp;",
        )],
    ),
];
