// The primary ray through a pixel: the lecture's pinhole camera. `offset` is where in the pixel,
// in pixels from its corner: 0 for the lecture's single ray.

fn primary_ray(pixel: vec2u, size: vec2u, offset: vec2f) -> Ray {
    let w = f32(size.x);
    let h = f32(size.y);
    // The lecture maps pixel px to 2 px / w - 1, with no half-pixel offset; its row 0 is the
    // bottom row (GL), ours is the top, so y counts up from the last row. x is scaled by the
    // aspect ratio so that pixels stay square (it is exactly 1 for the lecture's 512 x 512).
    let x = (2.0 * (f32(pixel.x) + offset.x) / w - 1.0) * (w / h);
    let y = 2.0 * (f32(size.y - 1u - pixel.y) + offset.y) / h - 1.0;
    let m = scene.camera.world_from_camera;
    // The image plane is at distance 1: a 90 degree field of view.
    return Ray((m * vec4f(0.0, 0.0, 0.0, 1.0)).xyz, normalize((m * vec4f(x, y, -1.0, 0.0)).xyz));
}

// Antialiasing: SAMPLE_GRID x SAMPLE_GRID stratified, seeded samples per pixel. At 1 the
// single sample is the lecture's, at the pixel's corner with no offset.
override SAMPLE_GRID: u32 = 1u;

// A pixel's colour: the mean of its samples' rays.
fn pixel_color(pixel: vec2u, size: vec2u) -> vec3f {
    // The single sample is traced outside any loop (docs/speed.md, rule 1).
    if SAMPLE_GRID == 1u {
        return raytrace(primary_ray(pixel, size, vec2f(0.0)));
    }
    // One loop over the grid rather than one per axis: nested loops cost more again.
    var color = vec3f(0.0);
    let samples = SAMPLE_GRID * SAMPLE_GRID;
    for (var i = 0u; i < samples; i += 1u) {
        color += raytrace(primary_ray(pixel, size, sample_offset(pixel, i % SAMPLE_GRID, i / SAMPLE_GRID)));
    }
    return color / f32(samples);
}

// Where in the pixel sample (sx, sy) of the grid falls: a seeded random point in its stratum.
fn sample_offset(pixel: vec2u, sx: u32, sy: u32) -> vec2f {
    let h = hash(hash(hash(pixel.x ^ params.seed) ^ pixel.y) ^ (sy * SAMPLE_GRID + sx));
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
