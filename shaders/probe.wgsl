// Probes for the stability tests: the stage's own functions, run on rays the test chooses
// instead of on pixels. The framework composes this file with a stage's modules (less main.wgsl).
// kind 0: the closest hit; 1: the closest hit and whether the light reaches it (light_visible);
// 2: the closest hit, its next ray started into the surface; the float probe lives in
// probe_float.wgsl.

struct ProbeRay {
    origin: vec4f,
    dir: vec4f,
}

struct ProbeHit {
    t: f32,
    object: i32,
    // kind 1: 1 if the light reaches the hit point.
    lit: u32,
    _pad: u32,
    n: vec4f,
    // The hit point, as the stage computes it.
    p: vec4f,
    // The bound on p's error (zero for the lecture's method).
    err: vec4f,
    // Where the stage starts the next ray on the side the normal faces (its shadow ray's origin),
    // or for kind 2 on the other side (a refracted ray's).
    spawn: vec4f,
}

@group(0) @binding(5) var<storage, read> probe_rays: array<ProbeRay>;
@group(0) @binding(6) var<storage, read_write> probe_hits: array<ProbeHit>;

override PROBE_KIND: u32 = 0u;

@compute @workgroup_size(64)
fn probe_main(@builtin(global_invocation_id) id: vec3u) {
    copy_scene();
    let i = id.x;
    if i >= arrayLength(&probe_rays) {
        return;
    }
    let r = Ray(probe_rays[i].origin.xyz, probe_rays[i].dir.xyz);
    let h = closest_hit(r);
    var lit = 0u;
    if PROBE_KIND == 1u && h.object >= 0 && light_visible(h) {
        lit = 1u;
    }
    var spawn = vec3f(0.0);
    if h.object >= 0 {
        spawn = offset_origin(h, select(h.n, -h.n, PROBE_KIND == 2u), 0.01);
    }
    probe_hits[i] = ProbeHit(h.t, h.object, lit, 0u, vec4f(h.n, 0.0), vec4f(h.p, 0.0), vec4f(h.err, 0.0), vec4f(spawn, 0.0));
}
