// Many rays (Programs 16.11-16.13). WGSL, like GLSL, has no recursion, so the ray tree is walked
// with an explicit stack.
//
// Every material here is linear in what its secondary rays see:
//     colour = lighting x (base x albedo + reflect x seen_reflected + refract x seen_refracted)
// so a pending ray needs only its weight, the product of the factors above it, and the pixel is
// the sum of weight x lighting x base x albedo over the tree. Nothing is returned up the stack,
// so there is no per-entry phase to update (the book's `stack[i].phase++` after a push is what
// Mesa 22.3.6 miscompiles) and each waiting ray is taken exactly once.
//
// The ray being traced stays in registers, and one child of each hit is traced next: only a
// sibling left for later goes into the array. Walking a tree of depth D whose nodes have at most
// B children that way leaves at most (D - 1)(B - 1) rays waiting, so the framework prepends
// STACK_SIZE from the scene's materials (B) and the maximum depth (D): 3 for `combined` at depth 4,
// none (an array of 1) where no material sends two rays.

// Up to this many entries the push and the pop are written over every entry with constant
// indices, which keeps the stack in registers (docs/speed.md, rule 2). Past it they index the
// array directly: the unrolled form's code grows with the stack, and so does the time the driver
// takes to compile it, which at the deepest `--depth` would be many seconds.
const REGISTER_STACK: u32 = 16u;

struct Pending {
    ray: Ray,
    weight: vec3f,
    depth: u32,
}

fn raytrace(primary: Ray) -> vec3f {
    var stack: array<Pending, STACK_SIZE>;
    var top = 0u;
    // The ray being traced. Keeping it out of the array matters on lavapipe, where the array's
    // traffic was a third of the stage's time (docs/speed.md, rule 2).
    var e = Pending(primary, vec3f(1.0), 1u);
    var color = vec3f(0.0);
    loop {
        var has_next = false;
        var next: Pending;
        let h = trace(e.ray);
        // A miss is black.
        if h.object >= 0 {
            let m = material(h.material);
            let w = e.weight * lighting(e.ray, h);
            if m.base != 0.0 {
                color += w * m.base * albedo(h);
            }
            if e.depth < frame.max_depth {
                var reflect_weight = w * m.reflect;
                var refracted: Pending;
                var has_refracted = false;
                if m.refract != 0.0 {
                    let ratio = select(m.ior_ratio, 1.0 / m.ior_ratio, h.inside);
                    let t = refract(e.ray.dir, h.n, ratio);
                    if dot(t, t) == 0.0 {
                        // Total internal reflection: the refracted share goes to the mirror ray.
                        reflect_weight += w * m.refract;
                    } else if worth_tracing(w * m.refract) {
                        refracted = Pending(Ray(offset_origin(h, -h.n, 0.001), normalize(t)), w * m.refract, e.depth + 1u);
                        has_refracted = true;
                    }
                }
                // The mirror ray is traced next and the refracted one waits, if there are both.
                if worth_tracing(reflect_weight) {
                    next = Pending(Ray(offset_origin(h, h.n, 0.001), reflect(e.ray.dir, h.n)), reflect_weight, e.depth + 1u);
                    has_next = true;
                    if has_refracted && top < STACK_SIZE {
                        // stack[top] = refracted, written so that every index is a constant
                        // once the loop is unrolled (see the pop below).
                        if STACK_SIZE <= REGISTER_STACK {
                            for (var i = 0u; i < STACK_SIZE; i += 1u) {
                                if i == top {
                                    stack[i] = refracted;
                                }
                            }
                        } else {
                            stack[top] = refracted;
                        }
                        top += 1u;
                    }
                } else if has_refracted {
                    next = refracted;
                    has_next = true;
                }
            }
        }
        if has_next {
            e = next;
        } else if top > 0u {
            top -= 1u;
            // e = stack[top]. An array indexed by a per-pixel value lives in memory on a SIMD
            // CPU driver, and each access is a gather or scatter lane by lane; with constant
            // indices the array stays in registers (docs/speed.md, rule 2).
            if STACK_SIZE <= REGISTER_STACK {
                for (var i = 0u; i < STACK_SIZE; i += 1u) {
                    if i == top {
                        e = stack[i];
                    }
                }
            } else {
                e = stack[top];
            }
        } else {
            break;
        }
    }
    return color;
}

// A ray whose largest weight is below the threshold cannot change the pixel by much: skip it.
fn worth_tracing(weight: vec3f) -> bool {
    return max(max(weight.x, weight.y), weight.z) > frame.threshold;
}
