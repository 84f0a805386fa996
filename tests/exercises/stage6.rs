//! Stage 6's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const CHECKER: &str = "return vec3f((cell.x + cell.y) % 2.0);";
const LAYER: &str = "m.texture + select(0, i32(h.face), m.pattern == PATTERN_ROOM_FACES)";
const ACROSS: &str = "    return vec2f(select(s.z, s.y, axis == 2u), select(s.y, s.x, axis != 0u));";
const LONGEST: &str = "max(max(size.x, size.y), size.z)";

pub const CASES: &[Case] = &[
    // Textures.
    wrong(
        "texture",
        "the checkerboard white where even",
        &[(CHECKER, "return vec3f(1.0 - (cell.x + cell.y) % 2.0);")],
    )
    .saying("the checkerboard"),
    wrong(
        "texture",
        "12 squares across, not 24",
        &[("floor(24.0 * h.uv)", "floor(12.0 * h.uv)")],
    )
    .saying("the checkerboard"),
    wrong(
        "texture",
        "the squares not floored",
        &[("floor(24.0 * h.uv)", "24.0 * h.uv")],
    )
    .saying("the checkerboard"),
    wrong(
        "texture",
        "the checkerboard of the columns alone",
        &[("(cell.x + cell.y) % 2.0", "cell.x % 2.0")],
    ),
    wrong(
        "texture",
        "every sky box face the first face's image",
        &[(LAYER, "m.texture")],
    )
    .saying("the labelled sky"),
    wrong(
        "texture",
        "the face added to every image's layer",
        &[(LAYER, "m.texture + i32(h.face)")],
    ),
    wrong(
        "texture",
        "a plain colour's branch left out",
        &[(
            "    if m.pattern == PATTERN_COLOR {\n        return m.color;\n    }\n",
            "",
        )],
    )
    .saying("a plain colour (stage 10)"),
    wrong(
        "texture",
        "the image tinted by the material's colour",
        &[(
            "return texel(h.uv, m.texture + select",
            "return m.color * texel(h.uv, m.texture + select",
        )],
    ),
    wrong("texture", "v not turned over", &[("vec2f(uv.x, 1.0 - uv.y)", "uv")]),
    wrong(
        "texture",
        "u turned over too",
        &[("vec2f(uv.x, 1.0 - uv.y)", "vec2f(1.0 - uv.x, 1.0 - uv.y)")],
    ),
    wrong(
        "texture",
        "u and v swapped",
        &[("vec2f(uv.x, 1.0 - uv.y)", "vec2f(1.0 - uv.y, uv.x)")],
    ),
    wrong(
        "texture",
        "the first layer for every image",
        &[(", layer, 0.0).rgb", ", 0, 0.0).rgb")],
    ),
    wrong(
        "texture",
        "the nearest texel, not filtered",
        &[(
            "return textureSampleLevel(textures, linear_repeat, vec2f(uv.x, 1.0 - uv.y), layer, 0.0).rgb;",
            "return textureLoad(textures, vec2i(vec2f(uv.x, 1.0 - uv.y) * vec2f(textureDimensions(textures))), layer, 0).rgb;",
        )],
    ),
    same(
        "texture",
        "the checkerboard's parity in integers",
        &[(CHECKER, "return vec3f(f32((i32(cell.x) + i32(cell.y)) % 2));")],
    ),
    same(
        "texture",
        "the parity as twice the fraction of half",
        &[(CHECKER, "return vec3f(2.0 * fract(0.5 * (cell.x + cell.y)));")],
    ),
    same(
        "texture",
        "an if for the select",
        &[(
            "return texel(h.uv, m.texture + select(0, i32(h.face), m.pattern == PATTERN_ROOM_FACES));",
            "var layer = m.texture;\n    if m.pattern == PATTERN_ROOM_FACES {\n        layer += i32(h.face);\n    }\n    return texel(h.uv, layer);",
        )],
    ),
    same(
        "texture",
        "1 - v as -v + 1",
        &[("vec2f(uv.x, 1.0 - uv.y)", "vec2f(uv.x, -uv.y + 1.0)")],
    ),
    // The box's texture coordinates.
    wrong(
        "box_uv",
        "each coordinate by its own side",
        &[(
            "let s = (p - mins) / max(max(size.x, size.y), size.z);",
            "let s = (p - mins) / size;",
        )],
    ),
    wrong(
        "box_uv",
        "by the shortest side",
        &[(LONGEST, "min(min(size.x, size.y), size.z)")],
    ),
    wrong(
        "box_uv",
        "by the z side, the longest of stage 6's box",
        &[(LONGEST, "size.z")],
    )
    .saying("stage 10"),
    wrong("box_uv", "not from mins", &[("(p - mins)", "p")]),
    wrong("box_uv", "from maxs", &[("(p - mins)", "(maxs - p)")]),
    wrong(
        "box_uv",
        "an x face (y, z), not (z, y)",
        &[(
            "select(s.z, s.y, axis == 2u), select(s.y, s.x, axis != 0u)",
            "select(s.y, s.y, axis == 2u), select(s.z, s.x, axis != 0u)",
        )],
    ),
    wrong(
        "box_uv",
        "a z face (x, y), not (y, x)",
        &[(
            "select(s.z, s.y, axis == 2u), select(s.y, s.x, axis != 0u)",
            "select(s.z, s.x, axis == 2u), select(s.y, select(s.x, s.y, axis == 2u), axis != 0u)",
        )],
    ),
    wrong(
        "box_uv",
        "u the coordinate along the axis",
        &[("select(s.z, s.y, axis == 2u)", "s[axis]")],
    ),
    same(
        "box_uv",
        "an if per axis",
        &[(
            ACROSS,
            "    if axis == 0u {\n        return vec2f(s.z, s.y);\n    }\n    if axis == 1u {\n        return vec2f(s.z, s.x);\n    }\n    return vec2f(s.y, s.x);",
        )],
    ),
    same(
        "box_uv",
        "the longest side in another order",
        &[(LONGEST, "max(size.z, max(size.y, size.x))")],
    ),
    same(
        "box_uv",
        "a table indexed by the axis",
        &[(
            ACROSS,
            "    let across = array(vec2f(s.z, s.y), vec2f(s.z, s.x), vec2f(s.y, s.x));\n    return across[axis];",
        )],
    ),
    same(
        "box_uv",
        "times the reciprocal",
        &[(
            "let s = (p - mins) / max(max(size.x, size.y), size.z);",
            "let s = (p - mins) * (1.0 / max(max(size.x, size.y), size.z));",
        )],
    ),
];
