//! Stage 2's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const ROOTS: &str = "t_near = (-b - root) / (2.0 * a);\n    let t_far = (-b + root) / (2.0 * a);";
const RETURN: &str = "*inside = t_near < 0.0;\n    return select(t_near, t_far, *inside);";
const SLABS: &str = "let t_mins = (mins - r.origin) / r.dir;\n    let t_maxs = (maxs - r.origin) / r.dir;";
const AXIS: &str = "var axis = 2u;\n    if t == slabs.x {\n        axis = 0u;\n    } else if t == slabs.y {\n        axis = 1u;\n    }";

pub const CASES: &[Case] = &[
    // sphere
    wrong(
        "sphere",
        "the far root for the near one",
        &[(
            ROOTS,
            "t_near = (-b + root) / (2.0 * a);\n    let t_far = (-b - root) / (2.0 * a);",
        )],
    ),
    wrong(
        "sphere",
        "the centre minus the origin (b's sign)",
        &[("let oc = r.origin - s.center;", "let oc = s.center - r.origin;")],
    ),
    wrong(
        "sphere",
        "the discriminant without its 4",
        &[("b * b - 4.0 * a * c", "b * b - a * c")],
    ),
    wrong(
        "sphere",
        "the roots over a, not 2a",
        &[(ROOTS, "t_near = (-b - root) / a;\n    let t_far = (-b + root) / a;")],
    ),
    wrong(
        "sphere",
        "the radius not squared",
        &[(
            "let c = dot(oc, oc) - s.radius * s.radius;",
            "let c = dot(oc, oc) - s.radius;",
        )],
    ),
    wrong(
        "sphere",
        "the near root from inside too",
        &[(RETURN, "*inside = t_near < 0.0;\n    return t_near;")],
    ),
    wrong(
        "sphere",
        "inside never set",
        &[(RETURN, "return select(t_near, t_far, t_near < 0.0);")],
    )
    .saying("inside the sphere, lit (stage 3)"),
    wrong(
        "sphere",
        "the miss test the wrong way round",
        &[("if disc < 0.0 ||", "if disc > 0.0 ||")],
    ),
    wrong(
        "sphere",
        "the far root always",
        &[(RETURN, "*inside = t_near < 0.0;\n    return t_far;")],
    )
    .saying("the camera moved, lit (stage 3)"),
    same(
        "sphere",
        "a = 1 for the unit direction",
        &[("let a = dot(r.dir, r.dir);", "let a = 1.0;")],
    ),
    same(
        "sphere",
        "an if for the select",
        &[(
            RETURN,
            "if t_near < 0.0 {\n        *inside = true;\n        return t_far;\n    }\n    return t_near;",
        )],
    ),
    same(
        "sphere",
        "the half b, with the discriminant over 4",
        &[
            ("let b = 2.0 * dot(r.dir, oc);", "let b = dot(r.dir, oc);"),
            ("b * b - 4.0 * a * c", "b * b - a * c"),
            (ROOTS, "t_near = (-b - root) / a;\n    let t_far = (-b + root) / a;"),
        ],
    ),
    same(
        "sphere",
        "the miss on the discriminant returned before the roots",
        &[
            (
                "let root = sqrt(disc);",
                "if disc < 0.0 {\n        return -1.0;\n    }\n    let root = sqrt(disc);",
            ),
            ("if disc < 0.0 || t_far < 0.0 {", "if t_far < 0.0 {"),
        ],
    ),
    same(
        "sphere",
        "(o - c).(o - c) written out",
        &[(
            "let c = dot(oc, oc) - s.radius * s.radius;",
            "let c = oc.x * oc.x + oc.y * oc.y + oc.z * oc.z - s.radius * s.radius;",
        )],
    ),
    // box
    // A loop over the axes is a learner's way too: the check's loop guard counts each loop's own
    // turns, so three a slab test pass.
    same(
        "box",
        "the slabs sorted in a loop over the axes",
        &[(
            "let t_min = min(t_mins, t_maxs);\n    let t_max = max(t_mins, t_maxs);",
            "var t_min: vec3f;\n    var t_max: vec3f;\n    for (var k = 0u; k < 3u; k += 1u) {\n        t_min[k] = min(t_mins[k], t_maxs[k]);\n        t_max[k] = max(t_mins[k], t_maxs[k]);\n    }",
        )],
    ),
    wrong(
        "box",
        "t_near the smallest entry, not the largest",
        &[(
            "let t_near = max(max(t_min.x, t_min.y), t_min.z);",
            "let t_near = min(min(t_min.x, t_min.y), t_min.z);",
        )],
    ),
    wrong(
        "box",
        "t_far the largest exit, not the smallest",
        &[(
            "let t_far = min(min(t_max.x, t_max.y), t_max.z);",
            "let t_far = max(max(t_max.x, t_max.y), t_max.z);",
        )],
    ),
    wrong(
        "box",
        "the entries and exits not sorted (no min and max)",
        &[(
            "let t_min = min(t_mins, t_maxs);\n    let t_max = max(t_mins, t_maxs);",
            "let t_min = t_mins;\n    let t_max = t_maxs;",
        )],
    ),
    wrong(
        "box",
        "the origin minus the corners (the distances' sign)",
        &[(
            SLABS,
            "let t_mins = (r.origin - mins) / r.dir;\n    let t_maxs = (r.origin - maxs) / r.dir;",
        )],
    ),
    wrong(
        "box",
        "the near slab from inside too",
        &[("let t = select(t_near, t_far, inside);", "let t = t_near;")],
    )
    .saying("inside the box, lit (stage 3)"),
    wrong(
        "box",
        "the axis from the entries, from inside too",
        &[(
            "let slabs = select(t_min, t_max, vec3<bool>(inside));",
            "let slabs = t_min;",
        )],
    ),
    wrong("box", "the axis always x", &[(AXIS, "var axis = 0u;")]).saying("the camera moved, lit (stage 3)"),
    wrong(
        "box",
        "no test that the slabs overlap",
        &[("if t_near >= t_far || t_far < 0.0 {", "if t_far < 0.0 {")],
    ),
    wrong(
        "box",
        "inside never set",
        &[("return SlabHit(t, axis, inside);", "return SlabHit(t, axis, false);")],
    )
    .saying("stage 7's labelled sky box"),
    same(
        "box",
        "the largest entry taken in another order",
        &[(
            "let t_near = max(max(t_min.x, t_min.y), t_min.z);",
            "let t_near = max(t_min.x, max(t_min.y, t_min.z));",
        )],
    ),
    same(
        "box",
        "an if for the selects",
        &[(
            "let t = select(t_near, t_far, inside);\n    let slabs = select(t_min, t_max, vec3<bool>(inside));",
            "var t = t_near;\n    var slabs = t_min;\n    if inside {\n        t = t_far;\n        slabs = t_max;\n    }",
        )],
    ),
    same(
        "box",
        "the axis tested z first",
        &[(
            AXIS,
            "var axis = 0u;\n    if t == slabs.z {\n        axis = 2u;\n    } else if t == slabs.y {\n        axis = 1u;\n    }",
        )],
    ),
    same(
        "box",
        "the direction's reciprocal, once",
        &[(
            SLABS,
            "let inv = 1.0 / r.dir;\n    let t_mins = (mins - r.origin) * inv;\n    let t_maxs = (maxs - r.origin) * inv;",
        )],
    ),
];
