// Stage 1's exercise 1: the sum (Program 16.1). Write `main` below; the check adds the lecture's
// arrays and 1000 seeded pairs with your shader and with the course's, and says where they differ.

// The lecture: each invocation adds one element of the two arrays, `outVals[thisRun] =
// inVals1[thisRun] + inVals2[thisRun]`, where thisRun is the invocation's own index,
// `gl_GlobalInvocationID.x`. Here the arrays are `lhs` and `rhs`, the result is `sum`, and the
// invocation's index is `id.x` (`id` is WGSL's global_invocation_id). The grid is rounded up to
// whole workgroups of WORKGROUP, so the last invocations run past the end: an index
// `i >= arrayLength(&sum)` must return without writing.
@compute @workgroup_size(WORKGROUP)
fn main(@builtin(global_invocation_id) id: vec3u, @builtin(num_workgroups) groups: vec3u) {
}
