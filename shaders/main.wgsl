// The compute entry point: one invocation per pixel.
// GLSL's `imageStore` becomes `textureStore`; `layout(local_size_x = ...)` becomes `@workgroup_size`.

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
// [0] rays traced in all, [1] the most in one pixel.
@group(0) @binding(4) var<storage, read_write> stats: array<atomic<u32>, 2>;

// Overridable so that the benchmark can run the lecture's 1 x 1 beside 8 x 8 and 16 x 16.
override WORKGROUP_X: u32 = 8u;
override WORKGROUP_Y: u32 = 8u;

var<workgroup> group_rays: atomic<u32>;
var<workgroup> group_max: atomic<u32>;

@compute @workgroup_size(WORKGROUP_X, WORKGROUP_Y)
fn main(@builtin(global_invocation_id) id: vec3u, @builtin(local_invocation_index) local: u32) {
    let size = textureDimensions(output);
    // The grid is rounded up to whole workgroups; the invocations past the edge draw nothing,
    // but still reach the barrier below, which every invocation of the group must.
    if all(id.xy < size) {
        let color = raytrace(primary_ray(id.xy, size));
        // No gamma and no tone mapping, as in the lecture; colours above 1 clamp here.
        textureStore(output, id.xy, vec4f(clamp(color, vec3f(0.0), vec3f(1.0)), 1.0));
        atomicAdd(&group_rays, rays_traced);
        atomicMax(&group_max, rays_traced);
    }
    // Sum within the workgroup first: one global atomic per group, not per pixel.
    workgroupBarrier();
    if local == 0u {
        atomicAdd(&stats[0], atomicLoad(&group_rays));
        atomicMax(&stats[1], atomicLoad(&group_max));
    }
}
