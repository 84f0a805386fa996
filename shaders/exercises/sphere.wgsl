// Stage 2's exercise 1: the ray and the sphere (Program 16.2). Write `sphere_t` below; the check
// traces your spheres beside the course's in the lecture's view and from inside the sphere, then
// lit as in stage 3 (where the far root and the inside flag show in the shading) with the camera
// moved and from inside, and says where they differ.

// The lecture: a point o + t d of the ray (`r.origin`, `r.dir`, unit length) lies on the sphere
// of centre `s.center` and radius `s.radius` where |o + t d - c|^2 = r^2, a quadratic
// a t^2 + b t + c = 0 in t with a = d.d, b = 2 d.(o - c) and c = (o - c).(o - c) - r^2. Its
// discriminant b^2 - 4ac below zero means a miss: return -1. Otherwise the roots are
// t = (-b -+ sqrt(b^2 - 4ac)) / 2a, t_near and t_far. Both negative: the sphere is behind the
// ray, a miss. t_near negative and t_far positive: the ray starts inside, so set `*inside` to
// true and return t_far. Both positive: return t_near (and `*inside` stays false).
fn sphere_t(r: Ray, s: Sphere, inside: ptr<function, bool>) -> f32 {
    return -1.0;
}
