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
