//! Stage 7's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const UV: &str = "    let u = select(q.z, q.x, axis != 0u);
    let v = select(q.y, q.z, axis == 1u);
    return vec2f(select(u, 1.0 - u, face == 1u || face == 4u), select(v, 1.0 - v, face == 3u));";
const FLIPS: &str = "    return vec2f(select(u, 1.0 - u, face == 1u || face == 4u), select(v, 1.0 - v, face == 3u));";

const NORMAL: &str = "    let n = normalize((transpose(pl.plane_from_world) * vec4f(n_local, 0.0)).xyz);";
const UV_PLANE: &str = "    let uv = vec2f(q.x + 0.5 * pl.width, q.z + 0.5 * pl.depth) / extent;";

pub const CASES: &[Case] = &[
    // The sky box's faces.
    wrong(
        "room",
        "face 5 (behind the lecture's camera) mirrored",
        &[("face == 1u || face == 4u", "face == 1u || face == 4u || face == 5u")],
    )
    .saying("face 5"),
    wrong(
        "room",
        "every wall laid as it reads from inside: left for right",
        &[("face == 1u || face == 4u", "face == 0u || face == 5u")],
    )
    .saying("face 4"),
    wrong(
        "room",
        "every face laid as it reads from inside, the floor and ceiling too",
        &[(
            "face == 1u || face == 4u",
            "face == 0u || face == 2u || face == 3u || face == 5u",
        )],
    ),
    wrong(
        "room",
        "no face turned: u and v straight from q",
        &[(FLIPS, "    return vec2f(u, v);")],
    ),
    wrong(
        "room",
        "the +x wall (face 1) not mirrored",
        &[("face == 1u || face == 4u", "face == 4u")],
    )
    .saying("face 1"),
    wrong(
        "room",
        "the ceiling's image not turned round",
        &[("select(v, 1.0 - v, face == 3u)", "v")],
    )
    .saying("face 3"),
    wrong(
        "room",
        "the floor turned round instead of the ceiling",
        &[("face == 3u));", "face == 2u));")],
    )
    .saying("face 2"),
    wrong(
        "room",
        "the floor's and ceiling's u and v swapped",
        &[(
            "    let u = select(q.z, q.x, axis != 0u);
    let v = select(q.y, q.z, axis == 1u);",
            "    let u = select(select(q.z, q.x, axis != 0u), q.z, axis == 1u);
    let v = select(q.y, q.x, axis == 1u);",
        )],
    ),
    wrong(
        "room",
        "v up the y axis on every face: the floor and ceiling smeared",
        &[("    let v = select(q.y, q.z, axis == 1u);", "    let v = q.y;")],
    ),
    wrong(
        "room",
        "the face's number for its axis: the +x wall takes q.x",
        &[("select(q.z, q.x, axis != 0u)", "select(q.z, q.x, face != 0u)")],
    )
    .saying("face 1"),
    same(
        "room",
        "a switch on the face",
        &[(
            UV,
            "    switch face {
        case 0u: { return vec2f(q.z, q.y); }
        case 1u: { return vec2f(1.0 - q.z, q.y); }
        case 2u: { return vec2f(q.x, q.z); }
        case 3u: { return vec2f(q.x, 1.0 - q.z); }
        case 4u: { return vec2f(1.0 - q.x, q.y); }
        default: { return vec2f(q.x, q.y); }
    }",
        )],
    ),
    same(
        "room",
        "an if chain on the axis, then each coordinate turned with an if",
        &[(
            UV,
            "    var uv: vec2f;
    if axis == 0u {
        uv = vec2f(q.z, q.y);
    } else if axis == 1u {
        uv = vec2f(q.x, q.z);
    } else {
        uv = vec2f(q.x, q.y);
    }
    if face == 1u || face == 4u {
        uv.x = 1.0 - uv.x;
    }
    if face == 3u {
        uv.y = 1.0 - uv.y;
    }
    return uv;",
        )],
    ),
    same(
        "room",
        "the turns as abs(flip - uv)",
        &[(
            FLIPS,
            "    let flip = vec2f(select(0.0, 1.0, face == 1u || face == 4u), select(0.0, 1.0, face == 3u));
    return abs(flip - vec2f(u, v));",
        )],
    ),
    same(
        "room",
        "the faces named in the other order",
        &[("face == 1u || face == 4u", "face == 4u || face == 1u")],
    ),
    // The floor.
    wrong(
        "floor",
        "one-sided: the normal always up",
        &[("vec3f(0.0, -sign(d.y), 0.0)", "vec3f(0.0, 1.0, 0.0)")],
    )
    .saying("under the floor"),
    wrong(
        "floor",
        "the normal facing away from the ray",
        &[("vec3f(0.0, -sign(d.y), 0.0)", "vec3f(0.0, sign(d.y), 0.0)")],
    ),
    wrong(
        "floor",
        "the normal left in plane space",
        &[(NORMAL, "    let n = n_local;")],
    )
    .saying("upright mirrors"),
    wrong(
        "floor",
        "the normal moved with plane_from_world, not its transpose",
        &[(
            NORMAL,
            "    let n = normalize((pl.plane_from_world * vec4f(n_local, 0.0)).xyz);",
        )],
    )
    .saying("upright mirrors"),
    wrong(
        "floor",
        "hits behind the ray kept (t <= 0 not tested)",
        &[("if t <= 0.0 || t >= (*best).t {", "if t >= (*best).t {")],
    ),
    wrong(
        "floor",
        "nearer hits not kept: the floor drawn over the objects",
        &[("if t <= 0.0 || t >= (*best).t {", "if t <= 0.0 {")],
    )
    .saying("the sphere"),
    wrong(
        "floor",
        "unbounded: an infinite plane",
        &[("abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth", "false")],
    ),
    wrong(
        "floor",
        "the bounds by the whole width and depth, not half",
        &[(
            "abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth",
            "abs(q.x) > pl.width || abs(q.z) > pl.depth",
        )],
    ),
    wrong(
        "floor",
        "width and depth swapped in the bounds",
        &[(
            "abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth",
            "abs(q.x) > 0.5 * pl.depth || abs(q.z) > 0.5 * pl.width",
        )],
    ),
    wrong(
        "floor",
        "the bounds tested on the world point, not the plane's",
        &[(
            "abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth",
            "abs(r.origin.x + t * r.dir.x) > 0.5 * pl.width || abs(r.origin.z + t * r.dir.z) > 0.5 * pl.depth",
        )],
    ),
    wrong(
        "floor",
        "t from the world ray, not the plane-space one",
        &[("let t = -o.y / d.y;", "let t = -r.origin.y / r.dir.y;")],
    ),
    wrong(
        "floor",
        "t with its sign lost",
        &[("let t = -o.y / d.y;", "let t = o.y / d.y;")],
    ),
    wrong(
        "floor",
        "the direction moved as a point (w = 1)",
        &[("vec4f(r.dir, 0.0)", "vec4f(r.dir, 1.0)")],
    ),
    wrong(
        "floor",
        "the uv scaled by width and depth apart: oblong squares",
        &[(
            UV_PLANE,
            "    let uv = vec2f(q.x + 0.5 * pl.width, q.z + 0.5 * pl.depth) / vec2f(pl.width, pl.depth);",
        )],
    ),
    wrong(
        "floor",
        "the uv scaled by the width, not the larger side",
        &[("let extent = max(pl.width, pl.depth);", "let extent = pl.width;")],
    )
    .saying("deeper floor"),
    wrong(
        "floor",
        "the uv not moved to the rectangle's corner",
        &[(UV_PLANE, "    let uv = vec2f(q.x, q.z) / extent;")],
    ),
    wrong(
        "floor",
        "the uv from the far corner",
        &[(
            UV_PLANE,
            "    let uv = vec2f(q.x - 0.5 * pl.width, q.z - 0.5 * pl.depth) / extent;",
        )],
    ),
    wrong(
        "floor",
        "the uv from the world point, not the plane's",
        &[(
            UV_PLANE,
            "    let uv = vec2f(r.origin.x + t * r.dir.x + 0.5 * pl.width, r.origin.z + t * r.dir.z + 0.5 * pl.depth) / extent;",
        )],
    ),
    wrong(
        "floor",
        "the hit point left in plane space",
        &[("*best = Hit(t, r.origin + t * r.dir, n,", "*best = Hit(t, q, n,")],
    ),
    same(
        "floor",
        "the robust method's test for a parallel ray",
        &[("    if d.y == 0.0 {", "    if abs(d.y) < 1.0e-30 {")],
    ),
    same(
        "floor",
        "t as o.y / -d.y",
        &[("let t = -o.y / d.y;", "let t = o.y / -d.y;")],
    ),
    same(
        "floor",
        "the bounds as the rectangle's inside, negated",
        &[(
            "abs(q.x) > 0.5 * pl.width || abs(q.z) > 0.5 * pl.depth",
            "!(abs(q.x) <= 0.5 * pl.width && abs(q.z) <= 0.5 * pl.depth)",
        )],
    ),
    same(
        "floor",
        "the side with a select",
        &[(
            "vec3f(0.0, -sign(d.y), 0.0)",
            "vec3f(0.0, select(1.0, -1.0, d.y > 0.0), 0.0)",
        )],
    ),
    same(
        "floor",
        "normalize(x) as x / length(x)",
        &[(
            NORMAL,
            "    let m = (transpose(pl.plane_from_world) * vec4f(n_local, 0.0)).xyz;
    let n = m / length(m);",
        )],
    ),
    same(
        "floor",
        "the normal as row 1 of plane_from_world, signed",
        &[(
            NORMAL,
            "    let pfw = pl.plane_from_world;
    let n = normalize(-sign(d.y) * vec3f(pfw[0].y, pfw[1].y, pfw[2].y));",
        )],
    ),
    same(
        "floor",
        "each part of the uv divided on its own",
        &[(
            UV_PLANE,
            "    let uv = vec2f((q.x + 0.5 * pl.width) / extent, (q.z + 0.5 * pl.depth) / extent);",
        )],
    ),
];
