// Stage 9's exercise 2: total internal reflection. Write `bend` below; the check traces the
// lecture's view, the camera moved, the light moved, and from inside the glass sphere, at its
// centre and off it, where the leaving bend meets surfaces past the critical angle.

// Snell's law: a ray of unit direction d crossing a surface whose unit normal n faces the side
// d comes from is bent by the ratio n1/n2, as WGSL's built-in `refract(d, n, ratio)` computes
// (given below). Leaving the denser medium (a ratio above 1), past the critical angle no ray
// gets through: that is total internal reflection, which `refract` says by returning the zero
// vector, and all the light is mirrored off the surface instead. Return the direction the ray
// goes on in, of unit length: a zero direction must never be traced.
fn bend(d: vec3f, n: vec3f, ratio: f32) -> vec3f {
    let t = refract(d, n, ratio);
    return normalize(t);
}
