// Ray/sphere intersection: the lecture's quadratic, and beside it the robust method's stable form
// of Ray Tracing Gems ch. 7 (Haines, Gunther, Akenine-Moller).

// The closest root of |o + t d - c|^2 = r^2 in front of the ray, or -1 when there is none.
// Sets `inside` when the ray starts inside the sphere (t_near < 0 < t_far: the far root counts).
fn sphere_t(r: Ray, s: Sphere, inside: ptr<function, bool>) -> f32 {
    // a t^2 + b t + c = 0, with the discriminant b^2 - 4ac.
    let oc = r.origin - s.center;
    let a = dot(r.dir, r.dir);
    let b = 2.0 * dot(r.dir, oc);
    let c = dot(oc, oc) - s.radius * s.radius;
    let disc = b * b - 4.0 * a * c;
    let root = sqrt(disc);
    let t_near = (-b - root) / (2.0 * a);
    let t_far = (-b + root) / (2.0 * a);
    // No roots, or both behind the ray: a miss (one test after the roots: docs/speed.md).
    if disc < 0.0 || t_far < 0.0 {
        return -1.0;
    }
    *inside = t_near < 0.0;
    return select(t_near, t_far, *inside);
}

// The robust method's sphere_t. The direction is unit length, so a = 1 and b is half the
// lecture's; b^2 - c loses every digit far from the sphere, where the centre's squared distance
// from the ray keeps them.
fn sphere_t_robust(r: Ray, s: Sphere, inside: ptr<function, bool>) -> f32 {
    let oc = r.origin - s.center;
    let b = dot(oc, r.dir);
    let c = dot(oc, oc) - s.radius * s.radius;
    let perp = oc - b * r.dir;
    let disc = s.radius * s.radius - dot(perp, perp);
    if disc < 0.0 {
        return -1.0;
    }
    // Add the root to b's own sign, so nothing cancels; the other root comes from c = t0 t1.
    let q = -(b + select(1.0, -1.0, b < 0.0) * sqrt(disc));
    if q == 0.0 {
        return -1.0;
    }
    let t_near = min(c / q, q);
    let t_far = max(c / q, q);
    if t_far < 0.0 {
        return -1.0;
    }
    *inside = t_near < 0.0;
    return select(t_near, t_far, *inside);
}

// `hit_spheres`, one call of `hit_sphere` per sphere of the scene (of `hit_sphere_robust` with
// the robust method), is generated (docs/speed.md, rule 7).
fn hit_sphere(r: Ray, i: u32, best: ptr<function, Hit>) {
    let s = spheres[i];
    var inside = false;
    let t = sphere_t(r, s, &inside);
    if t < 0.0 || t >= (*best).t {
        return;
    }
    let p = r.origin + t * r.dir;
    let n = normalize(p - s.center);
    *best = Hit(t, p, select(n, -n, inside), sphere_uv(s, n), s.material, 0u, OBJECT_SPHERE + i32(i), inside, vec3f(0.0));
}

// The robust method's hit_sphere: the point in the sphere's own frame, so that its error is of
// the radius, not of the centre's distance from the world origin: a few roundings of r n (the
// normalisation and the product), and one more of each coordinate where the centre is added.
fn hit_sphere_robust(r: Ray, i: u32, best: ptr<function, Hit>) {
    let s = spheres[i];
    var inside = false;
    let t = sphere_t_robust(r, s, &inside);
    if t < 0.0 || t >= (*best).t {
        return;
    }
    let n = normalize((r.origin - s.center) + t * r.dir);
    let on_sphere = s.radius * n;
    let p = s.center + on_sphere;
    let err = gamma(6.0) * abs(on_sphere) + gamma(1.0) * abs(p);
    *best = Hit(t, p, select(n, -n, inside), sphere_uv(s, n), s.material, 0u, OBJECT_SPHERE + i32(i), inside, err);
}

// The lecture's spherical texture coordinates, from the outward normal n; atan2 and asin are
// dear, so only for a textured surface. `s` is known when the shader is compiled (`i` is a
// constant at each call), and so is its material: indexed directly, the test folds away.
fn sphere_uv(s: Sphere, n: vec3f) -> vec2f {
    if materials[s.material].pattern == PATTERN_COLOR {
        return vec2f(0.0);
    }
    return vec2f(0.5 + atan2(-n.z, n.x) / (2.0 * PI), 0.5 - asin(-n.y) / PI);
}

const PI: f32 = 3.14159265358979;
