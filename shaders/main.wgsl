// One pixel, as the lecture's compute shader traces it: its colour, stored in the image.
// The entry point that calls this for each pixel is generated (`--print-shader` shows it).

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
// Rays of the ray tree traced for each pixel: a texture costs lavapipe less than an atomic.
@group(0) @binding(4) var ray_counts: texture_storage_2d<r32uint, write>;

// Off for the speed benchmarks, which count rays in a render of their own.
override COUNT_RAYS: bool = true;

fn trace_pixel(pixel: vec2u, size: vec2u) {
    rays_traced = 0u;
    let color = pixel_color(pixel, size);
    // Past the image's edge (the grid is whole workgroups) a pixel is traced but not stored,
    // rather than skipped with an early return (docs/speed.md, rule 3).
    if all(pixel < size) {
        // No gamma and no tone mapping, as in the lecture; colours above 1 clamp here.
        textureStore(output, pixel, vec4f(clamp(color, vec3f(0.0), vec3f(1.0)), 1.0));
        if COUNT_RAYS {
            textureStore(ray_counts, pixel, vec4u(rays_traced));
        }
    }
}
