// The check's object-id image (not part of any stage): which object, and which face, each
// pixel's primary ray hits, for the line that says where a learner's image differs.

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(4) var ray_counts: texture_storage_2d<r32uint, write>;

override COUNT_RAYS: bool = true;

fn trace_pixel(pixel: vec2u, size: vec2u) {
    rays_traced = 0u;
    let h = closest_hit(primary_ray(pixel, size, vec2f(0.0)));
    if all(pixel < size) {
        // Red is the object plus one (0 for a miss), green the face, each in 255ths.
        textureStore(output, pixel, vec4f(f32(h.object + 1) / 255.0, f32(h.face) / 255.0, 0.0, 1.0));
        if COUNT_RAYS {
            textureStore(ray_counts, pixel, vec4u(0u));
        }
    }
}
