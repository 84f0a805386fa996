//! Stage 10's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

const REFLECT_WEIGHT: &str =
    "let reflect_weight = select(w * m.reflect, w * m.reflect + w * m.refract, refracts && total);";
const REFLECTED: &str = "let reflected = Pending(Ray(offset_origin(h, h.n, 0.001), reflect(e.ray.dir, h.n)), reflect_weight, e.depth + 1u);";
const REFRACTED: &str =
    "let refracted = Pending(Ray(offset_origin(h, -h.n, 0.001), normalize(t)), w * m.refract, e.depth + 1u);";
const NEXT: &str = "            if c.reflects {
                e = c.reflected;
                from_stack = false;
            } else if c.refracts {
                e = c.refracted;
                from_stack = false;
            }";
const POP: &str = "            if top == 0u {
                break;
            }
            e = pop();";
const CUT: &str = "return max(max(weight.x, weight.y), weight.z) > params.threshold;";

pub const CASES: &[Case] = &[
    // The ray stack.
    wrong(
        "stack",
        "total internal reflection's share dropped",
        &[(REFLECT_WEIGHT, "let reflect_weight = w * m.reflect;")],
    )
    .saying("the two cubes"),
    wrong(
        "stack",
        "the children's origins swapped",
        &[
            (
                REFLECTED,
                "let reflected = Pending(Ray(offset_origin(h, -h.n, 0.001), reflect(e.ray.dir, h.n)), reflect_weight, e.depth + 1u);",
            ),
            (
                REFRACTED,
                "let refracted = Pending(Ray(offset_origin(h, h.n, 0.001), normalize(t)), w * m.refract, e.depth + 1u);",
            ),
        ],
    ),
    wrong(
        "stack",
        "the children's directions swapped",
        &[
            (
                REFLECTED,
                "let reflected = Pending(Ray(offset_origin(h, h.n, 0.001), normalize(t)), reflect_weight, e.depth + 1u);",
            ),
            (
                REFRACTED,
                "let refracted = Pending(Ray(offset_origin(h, -h.n, 0.001), reflect(e.ray.dir, h.n)), w * m.refract, e.depth + 1u);",
            ),
        ],
    ),
    wrong(
        "stack",
        "the child traced next pushed too: the refracted ray lost",
        &[("push(c.refracted);", "push(c.reflected);")],
    ),
    wrong("stack", "the loop never pops", &[("            e = pop();\n", "")]).saying("the loop never ends"),
    wrong(
        "stack",
        "a ray that sends none on ends the walk: nothing popped",
        &[(POP, "            break;")],
    ),
    wrong(
        "stack",
        "the ratio not inverted coming out",
        &[(
            "let ratio = select(m.ior_ratio, 1.0 / m.ior_ratio, h.inside);",
            "let ratio = m.ior_ratio;",
        )],
    ),
    wrong(
        "stack",
        "the ratios the wrong way round",
        &[(
            "let ratio = select(m.ior_ratio, 1.0 / m.ior_ratio, h.inside);",
            "let ratio = select(1.0 / m.ior_ratio, m.ior_ratio, h.inside);",
        )],
    ),
    wrong(
        "stack",
        "refracted about -n",
        &[(
            "let t = refract(e.ray.dir, h.n, ratio);",
            "let t = refract(e.ray.dir, -h.n, ratio);",
        )],
    ),
    wrong(
        "stack",
        "one level too deep (<= max_depth)",
        &[(
            "let deeper = e.depth < params.max_depth;",
            "let deeper = e.depth <= params.max_depth;",
        )],
    ),
    wrong(
        "stack",
        "the primary ray at depth 0",
        &[(
            "var e = Pending(primary, vec3f(1.0), 1u);",
            "var e = Pending(primary, vec3f(1.0), 0u);",
        )],
    ),
    wrong(
        "stack",
        "the refracted ray sent past the deepest level",
        &[(
            "let refracts = deeper && m.refract != 0.0;",
            "let refracts = m.refract != 0.0;",
        )],
    ),
    wrong(
        "stack",
        "the children's weights without the lighting",
        &[("let w = e.weight * lit(e.ray, h);", "let w = e.weight;")],
    ),
    wrong(
        "stack",
        "the hit's own share without the lighting",
        &[(
            "color += w * m.base * albedo(h);",
            "color += e.weight * m.base * albedo(h);",
        )],
    ),
    wrong(
        "stack",
        "the hit's own share without its colour",
        &[("color += w * m.base * albedo(h);", "color += w * m.base;")],
    ),
    wrong(
        "stack",
        "a zero refracted direction traced under total internal reflection",
        &[(
            "let has_refracted = refracts && !total && worth_tracing",
            "let has_refracted = refracts && worth_tracing",
        )],
    )
    .saying("the two cubes"),
    wrong(
        "stack",
        "the children's flags swapped",
        &[(
            "return Children(reflected, refracted, reflects, has_refracted);",
            "return Children(reflected, refracted, has_refracted, reflects);",
        )],
    ),
    wrong(
        "stack",
        "the refracted direction left unnormalised",
        &[("normalize(t)), w * m.refract", "t), w * m.refract")],
    )
    .saying("the three spheres"),
    same(
        "stack",
        "the refracted ray traced next and the mirror ray pushed",
        &[
            ("push(c.refracted);", "push(c.reflected);"),
            (
                NEXT,
                "            if c.refracts {
                e = c.refracted;
                from_stack = false;
            } else if c.reflects {
                e = c.reflected;
                from_stack = false;
            }",
            ),
        ],
    ),
    same(
        "stack",
        "the mirror ray about -n (reflect does not mind its sign)",
        &[("reflect(e.ray.dir, h.n)", "reflect(e.ray.dir, -h.n)")],
    ),
    same(
        "stack",
        "the total internal reflection share as one factor",
        &[(
            REFLECT_WEIGHT,
            "let reflect_weight = w * (m.reflect + select(0.0, m.refract, refracts && total));",
        )],
    ),
    same(
        "stack",
        "the pop in an if and the break in its else",
        &[(
            POP,
            "            if top > 0u {
                e = pop();
            } else {
                break;
            }",
        )],
    ),
    same(
        "stack",
        "the base share added even where it is 0",
        &[(
            "            if m.base != 0.0 {
                color += w * m.base * albedo(h);
            }",
            "            color += w * m.base * albedo(h);",
        )],
    ),
    same(
        "stack",
        "from_stack set once from whether a child goes on",
        &[(
            NEXT,
            "            from_stack = !(c.reflects || c.refracts);
            if c.reflects {
                e = c.reflected;
            } else if c.refracts {
                e = c.refracted;
            }",
        )],
    ),
    // The weight cut-off. Every weight in these scenes is grey (the lighting is one number, and
    // so is each material's factor), so a cut-off on the smallest channel, the mean or one
    // channel cannot be told from the largest.
    wrong(
        "cutoff",
        "the comparison the wrong way round",
        &[(CUT, "return max(max(weight.x, weight.y), weight.z) < params.threshold;")],
    ),
    wrong(
        "cutoff",
        "a fixed threshold of 0.01",
        &[(CUT, "return max(max(weight.x, weight.y), weight.z) > 0.01;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "the threshold taken in 255ths",
        &[(
            CUT,
            "return max(max(weight.x, weight.y), weight.z) > params.threshold * 255.0;",
        )],
    ),
    wrong(
        "cutoff",
        "no cut-off: every ray traced, even of weight 0",
        &[(CUT, "return true;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "the threshold ignored: any weight above 0",
        &[(CUT, "return max(max(weight.x, weight.y), weight.z) > 0.0;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "at least the threshold, not above it",
        &[(
            CUT,
            "return max(max(weight.x, weight.y), weight.z) >= params.threshold;",
        )],
    )
    .saying("threshold 0,"),
    wrong(
        "cutoff",
        "the weight's length for its largest channel",
        &[(CUT, "return length(weight) > params.threshold;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "the channels' sum for the largest",
        &[(CUT, "return weight.x + weight.y + weight.z > params.threshold;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "a fixed 1/255 for the threshold",
        &[(CUT, "return max(max(weight.x, weight.y), weight.z) > 1.0 / 255.0;")],
    )
    .saying("your ray tree is not"),
    wrong(
        "cutoff",
        "the default threshold written in, not params.threshold",
        &[(CUT, "return max(max(weight.x, weight.y), weight.z) > 0.5 / 255.0;")],
    )
    .saying("threshold 0.05"),
    same(
        "cutoff",
        "the largest channel taken the other way round",
        &[(CUT, "return max(weight.x, max(weight.y, weight.z)) > params.threshold;")],
    ),
    same(
        "cutoff",
        "any channel above the threshold",
        &[(CUT, "return any(weight > vec3f(params.threshold));")],
    ),
    same(
        "cutoff",
        "not at most the threshold",
        &[(
            CUT,
            "return !(max(max(weight.x, weight.y), weight.z) <= params.threshold);",
        )],
    ),
];
