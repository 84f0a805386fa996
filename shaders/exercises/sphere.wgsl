// Stage 2's exercise: the ray-sphere test (Program 16.2). Write `sphere_t` below; the check
// says "matches the lecture's image" when your spheres are the lecture's.

// The lecture: a point o + t d of the ray lies on the sphere of centre c and radius r where
// |o + t d - c|^2 = r^2, a quadratic a t^2 + b t + c = 0 in t with a = d.d, b = 2 d.(o - c) and
// c = (o - c).(o - c) - r^2. Its discriminant b^2 - 4ac below zero means a miss (return -1).
// Otherwise the roots are t = (-b -+ sqrt(b^2 - 4ac)) / 2a: return the nearer one in front of
// the ray, or, when the ray starts inside the sphere (the near root behind it, the far one
// ahead), set *inside and return the far one; -1 when both are behind.
fn sphere_t(r: Ray, s: Sphere, inside: ptr<function, bool>) -> f32 {
    return -1.0;
}
