// Stage 1's exercise 2: long arrays. Change `main` below so that every element is added however
// long the arrays are; the check adds the lecture's arrays and 6 000 000 seeded pairs (more than
// one row of workgroups holds) with your shader and the course's.

// The lecture's shader finds its element from `id.x` alone. A dispatch has at most 65 535
// workgroups along x, so for longer arrays `src/add.rs` dispatches rows of them: `groups.x`
// workgroups of WORKGROUP invocations along x, and `groups.y` rows (`groups` is WGSL's
// num_workgroups; `id`, the global_invocation_id, counts invocations, not workgroups). Each
// invocation must find its own element on that 2D grid: count the invocations of the rows
// before its own, then add its place along its row.
@compute @workgroup_size(WORKGROUP)
fn main(@builtin(global_invocation_id) id: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let i = id.x;
    if i >= arrayLength(&sum) {
        return;
    }
    sum[i] = lhs[i] + rhs[i];
}
