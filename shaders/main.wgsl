// The compute entry point: one invocation per column of ROWS_PER_INVOCATION pixels.
// GLSL's `imageStore` becomes `textureStore`; `layout(local_size_x = ...)` becomes `@workgroup_size`.

@group(0) @binding(0) var output: texture_storage_2d<rgba8unorm, write>;
// Rays of the ray tree traced for each pixel. A texture of its own rather than a shared atomic
// counter: on lavapipe a workgroup barrier and atomics cost more than the texture (the README's
// table of what paid).
@group(0) @binding(4) var ray_counts: texture_storage_2d<r32uint, write>;

// Off for the speed benchmarks, which count rays in a render of their own.
override COUNT_RAYS: bool = true;

// Antialiasing: SAMPLE_GRID x SAMPLE_GRID stratified, seeded samples per pixel. At 1 the
// single sample is the lecture's, at the pixel's corner with no offset.
override SAMPLE_GRID: u32 = 1u;

// On for the pipeline that traces the bands of a long render after its first.
override BANDED: bool = false;

// Overridable so that the benchmarks can run the lecture's 1 x 1 beside other shapes; the
// framework's default is 64 x 4 (`GpuKnobs` in framework/tracer.rs), which covers 64 x 16 pixels
// at four pixels per invocation.
override WORKGROUP_X: u32 = 64u;
override WORKGROUP_Y: u32 = 4u;

// Pixels each invocation traces, one under the other: 1 here, the lecture's one invocation per
// pixel, and 4 as the framework makes its pipelines (`GpuKnobs` in framework/tracer.rs, which
// also dispatches a quarter of the rows of invocations). On a CPU driver every invocation has a
// fixed cost of its own, before and after the code it runs, and four pixels share it
// (docs/speed.md, rule 8).
override ROWS_PER_INVOCATION: u32 = 1u;

@compute @workgroup_size(WORKGROUP_X, WORKGROUP_Y)
fn main(@builtin(global_invocation_id) id: vec3u) {
    copy_scene();
    let size = textureDimensions(output);
    var first = vec2u(id.x, id.y * ROWS_PER_INVOCATION);
    // A long render is traced in bands of rows, each dispatch starting at `frame.first_row`
    // (BANDED); other renders leave the offset out of their pipeline altogether.
    if BANDED {
        first.y += frame.first_row;
    }
    // Written out rather than a loop: lavapipe's compiler unrolls a loop only when its body is
    // small; a whole ray tracer is not, and straight-line code inside a loop that is left as a
    // loop runs slower there (docs/speed.md, rule 1). The tests are on a pipeline constant, so
    // they are decided when the pipeline is made and cost nothing per pixel. Four calls, as
    // MAX_ROWS_PER_INVOCATION in framework/tracer.rs says.
    trace_pixel(first, size);
    if ROWS_PER_INVOCATION > 1u {
        trace_pixel(first + vec2u(0u, 1u), size);
    }
    if ROWS_PER_INVOCATION > 2u {
        trace_pixel(first + vec2u(0u, 2u), size);
    }
    if ROWS_PER_INVOCATION > 3u {
        trace_pixel(first + vec2u(0u, 3u), size);
    }
}

// What the lecture's shader does for its one pixel: trace it and store its colour.
fn trace_pixel(pixel: vec2u, size: vec2u) {
    // The counter is the invocation's, and so counts this pixel's rays only from here.
    rays_traced = 0u;
    // The single sample is traced outside any loop (rule 1 again).
    var color = vec3f(0.0);
    if SAMPLE_GRID == 1u {
        color = raytrace(primary_ray(pixel, size, vec2f(0.0)));
    } else {
        // One loop over the grid rather than one per axis: nested loops cost more again.
        let samples = SAMPLE_GRID * SAMPLE_GRID;
        for (var i = 0u; i < samples; i += 1u) {
            color += raytrace(primary_ray(pixel, size, sample_offset(pixel, i % SAMPLE_GRID, i / SAMPLE_GRID)));
        }
        color /= f32(samples);
    }
    // The grid is rounded up to whole workgroups; the pixels past the edge draw nothing. They
    // are still traced (a ray from outside the image, never stored) rather than skipped with an
    // early return: after one, every later instruction runs under a per-lane mask, and lavapipe
    // then reads each uniform value lane by lane instead of once (docs/speed.md, rule 3).
    if all(pixel < size) {
        // No gamma and no tone mapping, as in the lecture; colours above 1 clamp here.
        textureStore(output, pixel, vec4f(clamp(color, vec3f(0.0), vec3f(1.0)), 1.0));
        if COUNT_RAYS {
            textureStore(ray_counts, pixel, vec4u(rays_traced));
        }
    }
}

// Where in the pixel sample (sx, sy) of the grid falls: a seeded random point in its stratum.
// (With one sample, `trace_pixel` takes the pixel's corner instead, as the lecture does.)
fn sample_offset(pixel: vec2u, sx: u32, sy: u32) -> vec2f {
    let h = hash(hash(hash(pixel.x ^ frame.seed) ^ pixel.y) ^ (sy * SAMPLE_GRID + sx));
    let jitter = vec2f(f32(h & 0xffffu), f32(h >> 16u)) / 65536.0;
    return (vec2f(f32(sx), f32(sy)) + jitter) / f32(SAMPLE_GRID);
}

// A 32-bit integer hash (the "lowbias32" mix of Chris Wellons' hash prospector).
fn hash(x: u32) -> u32 {
    var h = x;
    h ^= h >> 16u;
    h *= 0x7feb352du;
    h ^= h >> 15u;
    h *= 0x846ca68bu;
    h ^= h >> 16u;
    return h;
}
