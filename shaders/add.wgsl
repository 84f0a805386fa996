// Stage 1: add two arrays, one element per invocation (the lecture's first compute shader).
// GLSL's `buffer` blocks become `var<storage>`; `gl_GlobalInvocationID` becomes a builtin.

@group(0) @binding(0) var<storage, read> lhs: array<i32>;
@group(0) @binding(1) var<storage, read> rhs: array<i32>;
@group(0) @binding(2) var<storage, read_write> sum: array<i32>;

// WORKGROUP (invocations per workgroup) comes from `src/add.rs`, which prepends it.

@compute @workgroup_size(WORKGROUP)
fn main(@builtin(global_invocation_id) id: vec3u, @builtin(num_workgroups) groups: vec3u) {
    // Long arrays need a 2D grid (at most 65 535 workgroups per dimension); flatten it back.
    let i = id.x + id.y * groups.x * WORKGROUP;
    // The grid is rounded up to whole workgroups, so the last one runs past the end.
    if i >= arrayLength(&sum) {
        return;
    }
    // WGSL's i32 addition wraps on overflow, like the CPU check's wrapping_add.
    sum[i] = lhs[i] + rhs[i];
}
