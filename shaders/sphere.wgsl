// Ray/sphere intersection: the lecture's quadratic.

// The closest root of |o + t d - c|^2 = r^2 in front of the ray, or -1 when there is none.
// Sets `inside` when the ray starts inside the sphere (t_near < 0 < t_far: the far root counts).
fn sphere_t(r: Ray, s: Sphere, inside: ptr<function, bool>) -> f32 {
    let oc = r.origin - s.center;
    // The lecture's form: a t^2 + b t + c = 0 with the discriminant b^2 - 4ac.
    let a = dot(r.dir, r.dir);
    let b = 2.0 * dot(r.dir, oc);
    let c = dot(oc, oc) - s.radius * s.radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return -1.0;
    }
    let root = sqrt(disc);
    let t_near = (-b - root) / (2.0 * a);
    let t_far = (-b + root) / (2.0 * a);
    if t_far < 0.0 {
        return -1.0;
    }
    *inside = t_near < 0.0;
    return select(t_near, t_far, *inside);
}

fn hit_spheres(r: Ray, best: ptr<function, Hit>) {
    for (var i = 0u; i < scene.counts.x; i += 1u) {
        let s = scene.spheres[i];
        var inside = false;
        let t = sphere_t(r, s, &inside);
        if t < 0.0 || t >= (*best).t {
            continue;
        }
        let p = r.origin + t * r.dir;
        let n = normalize(p - s.center);
        // The lecture's spherical texture coordinates, from the outward normal.
        let u = 0.5 + atan2(-n.z, n.x) / (2.0 * PI);
        let v = 0.5 - asin(-n.y) / PI;
        *best = Hit(t, p, select(n, -n, inside), vec2f(u, v), s.material, 0u, OBJECT_SPHERE + i32(i), inside);
    }
}

const PI: f32 = 3.14159265358979;
