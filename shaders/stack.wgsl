// Many rays (Programs 16.11-16.13). WGSL, like GLSL, has no recursion, so the ray tree is walked
// with an explicit stack.
//
// Every material here is linear in what its secondary rays see:
//     colour = lighting x (base x albedo + reflect x seen_reflected + refract x seen_refracted)
// so a pending ray needs only its weight, the product of the factors above it, and the pixel is
// the sum of weight x lighting x base x albedo over the tree. Nothing is returned up the stack,
// so no entry has a phase to update (docs/stage10.md says why that matters), and each waiting ray
// is taken exactly once.
//
// The ray being traced stays in registers, and one child of each hit is traced next: only a
// sibling left for later goes into the array. Walking a tree of depth D whose nodes have at most
// B children that way leaves at most (D - 1)(B - 1) rays waiting, so the framework prepends
// STACK_SIZE from the scene's materials (B) and the maximum depth (D): 3 for `combined` at depth 4,
// none (an array of 1) where no material sends two rays.

struct Pending {
    ray: Ray,
    weight: vec3f,
    depth: u32,
}

// The stack, as the lecture keeps it: an array and its top, each invocation's own. `push(p)`
// and `pop()` are generated, over every entry with constant indices (docs/speed.md, rule 2).
var<private> stack: array<Pending, STACK_SIZE>;
var<private> top: u32;

fn raytrace(primary: Ray) -> vec3f {
    // Emptied for each primary ray, so that nothing of the last pixel's stays live.
    stack = array<Pending, STACK_SIZE>();
    top = 0u;
    // The ray being traced, kept out of the array, which matters on lavapipe (docs/speed.md,
    // rule 2).
    var e = Pending(primary, vec3f(1.0), 1u);
    var color = vec3f(0.0);
    loop {
        let h = trace(e.ray);
        // Whether the next ray comes off the stack: after a miss (which is black), or a hit that
        // sends no ray on.
        var from_stack = true;
        if h.object >= 0 {
            let m = material(h.material);
            let w = e.weight * lit(e.ray, h);
            if m.base != 0.0 {
                color += w * m.base * albedo(h);
            }
            let c = children(e, h, m, w);
            // The mirror ray is traced next and the refracted one waits, if there are both.
            if c.reflects && c.refracts && top < STACK_SIZE {
                push(c.refracted);
            }
            if c.reflects {
                e = c.reflected;
                from_stack = false;
            } else if c.refracts {
                e = c.refracted;
                from_stack = false;
            }
        }
        if from_stack {
            if top == 0u {
                break;
            }
            e = pop();
        }
    }
    return color;
}

// A hit's two children, and whether each is traced.
struct Children {
    reflected: Pending,
    refracted: Pending,
    reflects: bool,
    refracts: bool,
}

// The children of e's hit h, of material m, with w = e's weight x the lighting at h: both worked
// out as values, and booleans for which go on, as variables set under tests in the walk's loop
// are measurably slower (docs/speed.md, rule 10).
fn children(e: Pending, h: Hit, m: Material, w: vec3f) -> Children {
    let deeper = e.depth < params.max_depth;
    let refracts = deeper && m.refract != 0.0;
    let ratio = select(m.ior_ratio, 1.0 / m.ior_ratio, h.inside);
    let t = refract(e.ray.dir, h.n, ratio);
    // Total internal reflection: the refracted share goes to the mirror ray.
    let total = dot(t, t) == 0.0;
    let reflect_weight = select(w * m.reflect, w * m.reflect + w * m.refract, refracts && total);
    let reflected = Pending(Ray(offset_origin(h, h.n, 0.001), reflect(e.ray.dir, h.n)), reflect_weight, e.depth + 1u);
    let refracted = Pending(Ray(offset_origin(h, -h.n, 0.001), normalize(t)), w * m.refract, e.depth + 1u);
    let reflects = deeper && worth_tracing(reflected.weight);
    let has_refracted = refracts && !total && worth_tracing(refracted.weight);
    return Children(reflected, refracted, reflects, has_refracted);
}

// A ray whose largest weight is below the threshold cannot change the pixel by much: skip it.
fn worth_tracing(weight: vec3f) -> bool {
    return max(max(weight.x, weight.y), weight.z) > params.threshold;
}
