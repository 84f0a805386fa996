// The window's display program (the lecture's second shader program): one triangle that covers
// the screen, showing the ray-traced texture pixel for pixel.

@group(0) @binding(0) var image: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f {
    // (-1,-1), (3,-1), (-1,3): one triangle whose clipped part is the whole screen.
    let xy = vec2f(f32(i32(i & 1u) * 4 - 1), f32(i32(i >> 1u) * 4 - 1));
    return vec4f(xy, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) at: vec4f) -> @location(0) vec4f {
    // The window and the texture have the same size, so each fragment is one texel: no sampler.
    return textureLoad(image, vec2i(at.xy), 0);
}
