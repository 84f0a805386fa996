//! Stage 5's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const NORMAL: &str = "let n = normalize((transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 0.0)).xyz);";
const LOCAL_DIR: &str = "(b.box_from_world * vec4f(r.dir, 0.0)).xyz)";

pub const CASES: &[Case] = &[
    // The oriented box.
    wrong(
        "oriented",
        "the texture coordinates left at 0",
        &[(
            "let uv = box_uv(p_local.p, b.mins, b.maxs, s.axis);",
            "let uv = vec2f(0.0);",
        )],
    )
    .saying("the textured box (stage 6)"),
    wrong(
        "oriented",
        "the box-space direction normalised",
        &[(LOCAL_DIR, "normalize((b.box_from_world * vec4f(r.dir, 0.0)).xyz))")],
    )
    .saying("the box stretched"),
    wrong(
        "oriented",
        "the box-space point for the world's",
        &[(
            "*best = Hit(s.t, r.origin + s.t * r.dir, n,",
            "*best = Hit(s.t, p_local.p, n,",
        )],
    ),
    wrong(
        "oriented",
        "the origin moved as a direction (w = 0)",
        &[("vec4f(r.origin, 1.0)", "vec4f(r.origin, 0.0)")],
    ),
    wrong(
        "oriented",
        "the direction moved as a point (w = 1)",
        &[("vec4f(r.dir, 0.0)", "vec4f(r.dir, 1.0)")],
    ),
    wrong(
        "oriented",
        "the normal left in box space",
        &[(NORMAL, "let n = slab_normal(s, local.dir);")],
    ),
    wrong(
        "oriented",
        "the normal moved by box_from_world, not its transpose",
        &[(
            NORMAL,
            "let n = normalize((b.box_from_world * vec4f(slab_normal(s, local.dir), 0.0)).xyz);",
        )],
    ),
    wrong(
        "oriented",
        "the normal not normalised",
        &[(
            NORMAL,
            "let n = (transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 0.0)).xyz;",
        )],
    )
    .saying("the box stretched"),
    wrong(
        "oriented",
        "the normal's side from the world direction",
        &[("slab_normal(s, local.dir)", "slab_normal(s, r.dir)")],
    ),
    wrong(
        "oriented",
        "no test against the best hit so far",
        &[(" || s.t >= (*best).t", "")],
    )
    .saying("behind the sphere"),
    wrong("oriented", "no test for a miss", &[("s.t < 0.0 || ", "")]),
    wrong(
        "oriented",
        "the texture coordinates of the world point",
        &[("box_uv(p_local.p,", "box_uv(r.origin + s.t * r.dir,")],
    )
    .saying("the textured box (stage 6)"),
    wrong(
        "oriented",
        "the texture coordinates of the x faces on every face",
        &[("b.maxs, s.axis);", "b.maxs, 0u);")],
    )
    .saying("the textured box (stage 6)"),
    wrong(
        "oriented",
        "inside left false",
        &[("OBJECT_BOX + i32(i), s.inside", "OBJECT_BOX + i32(i), false")],
    )
    .saying("clear cubes (stage 10)"),
    wrong(
        "oriented",
        "the normal moved by world_from_box, normalised: right only for a rotation and a stretch",
        &[(
            NORMAL,
            "let n = normalize((b.world_from_box * vec4f(slab_normal(s, local.dir), 0.0)).xyz);",
        )],
    )
    .saying("sheared"),
    same(
        "oriented",
        "the point's terms in another order",
        &[(
            "*best = Hit(s.t, r.origin + s.t * r.dir, n,",
            "*best = Hit(s.t, r.dir * s.t + r.origin, n,",
        )],
    ),
    same(
        "oriented",
        "the world point as the box-space point moved back",
        &[(
            "*best = Hit(s.t, r.origin + s.t * r.dir, n,",
            "*best = Hit(s.t, (b.world_from_box * vec4f(p_local.p, 1.0)).xyz, n,",
        )],
    ),
    same(
        "oriented",
        "the early return's test negated",
        &[(
            "if s.t < 0.0 || s.t >= (*best).t {",
            "if !(s.t >= 0.0 && s.t < (*best).t) {",
        )],
    ),
    same(
        "oriented",
        "the ray moved by the 3 x 3 part and the translation",
        &[(
            "let local = Ray((b.box_from_world * vec4f(r.origin, 1.0)).xyz, (b.box_from_world * vec4f(r.dir, 0.0)).xyz);",
            "let m3 = mat3x3f(b.box_from_world[0].xyz, b.box_from_world[1].xyz, b.box_from_world[2].xyz);\n    let local = Ray(m3 * r.origin + b.box_from_world[3].xyz, m3 * r.dir);",
        )],
    ),
    same(
        "oriented",
        "the transpose as a row vector times the matrix",
        &[(
            NORMAL,
            "let n = normalize((vec4f(slab_normal(s, local.dir), 0.0) * b.box_from_world).xyz);",
        )],
    ),
    // The normal back to world space.
    wrong(
        "box_normal",
        "the normal moved by box_from_world, not its transpose",
        &[(
            NORMAL,
            "let n = normalize((b.box_from_world * vec4f(slab_normal(s, local.dir), 0.0)).xyz);",
        )],
    ),
    wrong(
        "box_normal",
        "the transpose of world_from_box",
        &[(
            NORMAL,
            "let n = normalize((transpose(b.world_from_box) * vec4f(slab_normal(s, local.dir), 0.0)).xyz);",
        )],
    ),
    wrong(
        "box_normal",
        "the normal not normalised",
        &[(
            NORMAL,
            "let n = (transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 0.0)).xyz;",
        )],
    )
    .saying("the box stretched"),
    wrong(
        "box_normal",
        "the normal moved as a point (w = 1) by world_from_box",
        &[(
            NORMAL,
            "let n = normalize((b.world_from_box * vec4f(slab_normal(s, local.dir), 1.0)).xyz);",
        )],
    ),
    wrong(
        "box_normal",
        "the normal's side from the world direction",
        &[("slab_normal(s, local.dir), 0.0", "slab_normal(s, r.dir), 0.0")],
    ),
    wrong(
        "box_normal",
        "the normal reversed",
        &[("let n = normalize(", "let n = -normalize(")],
    ),
    wrong(
        "box_normal",
        "the normal moved by world_from_box, normalised: right only for a rotation and a stretch",
        &[(
            NORMAL,
            "let n = normalize((b.world_from_box * vec4f(slab_normal(s, local.dir), 0.0)).xyz);",
        )],
    )
    .saying("sheared"),
    same(
        "box_normal",
        "a row vector times the matrix",
        &[(
            NORMAL,
            "let n = normalize((vec4f(slab_normal(s, local.dir), 0.0) * b.box_from_world).xyz);",
        )],
    ),
    same(
        "box_normal",
        "w = 1: box_from_world's last row is (0, 0, 0, 1)",
        &[(
            NORMAL,
            "let n = normalize((transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 1.0)).xyz);",
        )],
    ),
    same(
        "box_normal",
        "the 3 x 3 part transposed",
        &[(
            NORMAL,
            "let m = mat3x3f(b.box_from_world[0].xyz, b.box_from_world[1].xyz, b.box_from_world[2].xyz);\n    let n = normalize(transpose(m) * slab_normal(s, local.dir));",
        )],
    ),
    same(
        "box_normal",
        "w / length(w) for normalize(w)",
        &[(
            NORMAL,
            "let w = (transpose(b.box_from_world) * vec4f(slab_normal(s, local.dir), 0.0)).xyz;\n    let n = w / length(w);",
        )],
    ),
    same(
        "box_normal",
        "each component a dot with a column",
        &[(
            NORMAL,
            "let nl = slab_normal(s, local.dir);\n    let n = normalize(vec3f(dot(b.box_from_world[0].xyz, nl), dot(b.box_from_world[1].xyz, nl), dot(b.box_from_world[2].xyz, nl)));",
        )],
    ),
];
