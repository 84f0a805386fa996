// Stage 10's exercise: many rays with an explicit stack (Programs 16.11-16.13). Write
// `raytrace` below; the check says "matches the lecture's image" when your ray tree is the
// lecture's.

// The lecture, as this course walks the tree: start with the primary ray, weight 1, depth 1,
// and an empty stack (`stack = array<Pending, STACK_SIZE>(); top = 0u;`). In a loop: trace the
// ray; on a hit with material m, add weight x lighting(ray, h) x m.base x albedo(h) to the
// colour. Below `params.max_depth`, a hit sends a mirror ray (weight x lighting x m.reflect)
// and, where m.refract != 0, a refracted ray (weight x lighting x m.refract; under total
// internal reflection its share goes to the mirror ray), each started 0.001 off the surface,
// traced only where `worth_tracing(weight)`. Trace one next and `push` the other while
// `top < STACK_SIZE`; after a miss, or a hit that sends none, `pop()` the next ray, and stop
// when the stack is empty.
fn raytrace(primary: Ray) -> vec3f {
    let h = trace(primary);
    if h.object < 0 {
        return vec3f(0.0);
    }
    return lighting(primary, h) * material(h.material).base * albedo(h);
}
