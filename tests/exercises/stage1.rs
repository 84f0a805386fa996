//! Stage 1's exercises: answers written another way, which must pass, and mistakes, which
//! must fail. A missing bounds check is no case: wgpu's bounds checks drop (or clamp) a write
//! past the end, so no sum shows it.

use super::{Case, same, wrong};

const INDEX: &str = "let i = id.x + id.y * groups.x * WORKGROUP;";

pub const CASES: &[Case] = &[
    // add
    wrong(
        "add",
        "the difference for the sum",
        &[("lhs[i] + rhs[i]", "lhs[i] - rhs[i]")],
    )
    .saying("the lecture's arrays"),
    wrong(
        "add",
        "the bounds check the wrong way round",
        &[("if i >= arrayLength(&sum) {", "if i < arrayLength(&sum) {")],
    ),
    wrong(
        "add",
        "one array added to itself",
        &[("lhs[i] + rhs[i]", "lhs[i] + lhs[i]")],
    ),
    wrong("add", "a term left out", &[("lhs[i] + rhs[i]", "lhs[i]")]),
    wrong("add", "id.y for id.x", &[(INDEX, "let i = id.y;")]),
    // Local ids are the global ones in the first workgroup, which holds the lecture's arrays.
    wrong(
        "add",
        "the index within the workgroup (local_invocation_id) for the global one",
        &[("@builtin(global_invocation_id) id", "@builtin(local_invocation_id) id")],
    )
    .saying("in 1000 seeded pairs"),
    same(
        "add",
        "the terms in the other order",
        &[("lhs[i] + rhs[i]", "rhs[i] + lhs[i]")],
    ),
    same(
        "add",
        "the lecture's index alone (1000 pairs fit one row)",
        &[(INDEX, "let i = id.x;")],
    ),
    same(
        "add",
        "the write inside an if rather than after an early return",
        &[
            ("    sum[i] = lhs[i] + rhs[i];\n", ""),
            (
                "if i >= arrayLength(&sum) {\n        return;\n    }",
                "if i < arrayLength(&sum) {\n        sum[i] = lhs[i] + rhs[i];\n    }",
            ),
        ],
    ),
    same(
        "add",
        "the length of lhs for sum's",
        &[("arrayLength(&sum)", "arrayLength(&lhs)")],
    ),
    // grid
    wrong(
        "grid",
        "a row counted in workgroups, not invocations (WORKGROUP left out)",
        &[(INDEX, "let i = id.x + id.y * groups.x;")],
    )
    .saying("in 6 000 000 seeded pairs"),
    wrong(
        "grid",
        "id.y and id.x swapped",
        &[(INDEX, "let i = id.y + id.x * groups.x * WORKGROUP;")],
    ),
    wrong(
        "grid",
        "groups.y for groups.x",
        &[(INDEX, "let i = id.x + id.y * groups.y * WORKGROUP;")],
    ),
    wrong(
        "grid",
        "a row of one workgroup (groups.x left out)",
        &[(INDEX, "let i = id.x + id.y * WORKGROUP;")],
    ),
    same(
        "grid",
        "the rows first",
        &[(INDEX, "let i = id.y * groups.x * WORKGROUP + id.x;")],
    ),
    same(
        "grid",
        "the row's length named first",
        &[(INDEX, "let row = groups.x * WORKGROUP;\n    let i = id.x + id.y * row;")],
    ),
    same(
        "grid",
        "from the workgroup's id and the local index",
        &[
            (
                "@builtin(num_workgroups) groups: vec3u)",
                "@builtin(num_workgroups) groups: vec3u, @builtin(workgroup_id) wg: vec3u, @builtin(local_invocation_index) li: u32)",
            ),
            (INDEX, "let i = (wg.x + wg.y * groups.x) * WORKGROUP + li;"),
        ],
    ),
];
