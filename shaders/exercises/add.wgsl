// Stage 1's exercise 1: the sum (Program 16.1). Write `main` below; the check adds the lecture's
// arrays and 1000 seeded pairs with your shader and with the course's, and says where they differ.

// The lecture: each invocation adds one element of the two arrays, `outVals[thisRun] =
// inVals1[thisRun] + inVals2[thisRun]`, where thisRun is the invocation's own index,
// `gl_GlobalInvocationID.x`. Here the arrays are `lhs` and `rhs` (array<i32>, read), the result
// is `sum` (array<i32>, written), and the invocation's index is in `id` (WGSL's
// global_invocation_id, a vec3u). The dispatch is rounded up to whole workgroups of WORKGROUP
// invocations, so the last ones have no element: an index not below `arrayLength(&sum)` must
// return without writing. `groups` (num_workgroups) is for the next exercise.
@compute @workgroup_size(WORKGROUP)
fn main(@builtin(global_invocation_id) id: vec3u, @builtin(num_workgroups) groups: vec3u) {
}
