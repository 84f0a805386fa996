// Many rays (Programs 16.11-16.13). WGSL, like GLSL, has no recursion, so the ray tree is walked
// with an explicit stack.
//
// Every material here is linear in what its secondary rays see:
//     colour = lighting x (base x albedo + reflect x seen_reflected + refract x seen_refracted)
// so a pending ray needs only its weight, the product of the factors above it, and the pixel is
// the sum of weight x lighting x base x albedo over the tree. Nothing is returned up the stack,
// so there is no per-entry phase to update (the book's `stack[i].phase++` after a push is what
// Mesa 22.3.6 miscompiles) and each entry is popped exactly once.
//
// The framework sizes the stack: walking a tree of depth D whose nodes have at most B children
// depth-first holds at most (D - 1)(B - 1) + 1 pending rays, so it prepends STACK_SIZE from the
// scene's materials (B) and the maximum depth (D).

struct Pending {
    ray: Ray,
    weight: vec3f,
    depth: u32,
}

fn raytrace(primary: Ray) -> vec3f {
    var stack: array<Pending, STACK_SIZE>;
    stack[0] = Pending(primary, vec3f(1.0), 1u);
    var top = 1u;
    var color = vec3f(0.0);
    while top > 0u {
        top -= 1u;
        let e = stack[top];
        let h = trace(e.ray);
        // A miss is black.
        if h.object < 0 {
            continue;
        }
        let m = scene.materials[h.material];
        let w = e.weight * lighting(e.ray, h);
        if m.base != 0.0 {
            color += w * m.base * albedo(h);
        }
        if e.depth >= scene.frame.max_depth {
            continue;
        }
        var reflect_weight = w * m.reflect;
        if m.refract != 0.0 {
            let ratio = select(m.ior_ratio, 1.0 / m.ior_ratio, h.inside);
            let t = refract(e.ray.dir, h.n, ratio);
            if dot(t, t) == 0.0 {
                // Total internal reflection: the refracted share goes to the mirror ray.
                reflect_weight += w * m.refract;
            } else if worth_tracing(w * m.refract) && top < STACK_SIZE {
                stack[top] = Pending(Ray(offset_origin(h.p, -h.n, 0.001), normalize(t)), w * m.refract, e.depth + 1u);
                top += 1u;
            }
        }
        if worth_tracing(reflect_weight) && top < STACK_SIZE {
            stack[top] = Pending(Ray(offset_origin(h.p, h.n, 0.001), reflect(e.ray.dir, h.n)), reflect_weight, e.depth + 1u);
            top += 1u;
        }
    }
    return color;
}

// A ray whose largest weight is below the threshold cannot change the pixel by much: skip it.
fn worth_tracing(weight: vec3f) -> bool {
    return max(max(weight.x, weight.y), weight.z) > scene.frame.threshold;
}
