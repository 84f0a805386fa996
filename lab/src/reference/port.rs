//! The port itself: each function is named after, and follows, the WGSL function it ports, under
//! a `// ---- file.wgsl ----` line naming its file.

use image::RgbaImage;
use raystages::scene::{self, OBJECT_BOX, OBJECT_PLANE, OBJECT_ROOM, OBJECT_SPHERE, RenderParams, Scene, T_FAR};
use raystages::settings::{SEED, sample_grid};

use super::real::{M4, Real, V3, c, reflect, refract, sign};
use super::{Features, Method, Options, PixelHit, Walk};

// ---- ray.wgsl ----

#[derive(Clone, Copy, Debug)]
pub(super) struct Ray<T> {
    pub(super) origin: V3<T>,
    pub(super) dir: V3<T>,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct Hit<T> {
    pub(super) t: T,
    p: V3<T>,
    pub(super) n: V3<T>,
    uv: (T, T),
    material: u32,
    face: u32,
    pub(super) object: i32,
    inside: bool,
    /// Robust: a bound on each coordinate's rounding error in `p` (zero for the lecture's).
    err: V3<T>,
}

/// A point, and a bound on the rounding error of each of its coordinates.
#[derive(Clone, Copy, Debug)]
struct Bounded<T> {
    p: V3<T>,
    err: V3<T>,
}

/// pbrt's gamma(n): a bound on the relative error of n roundings in a row, in T's precision.
fn gamma<T: Real>(n: f64) -> T {
    let e = n * T::EPSILON / 2.0;
    c(e / (1.0 - e))
}

/// The same bound for the scene's own data, which is f32 whatever T is.
fn data_gamma<T: Real>(n: f64) -> T {
    c(f64::from(gamma::<f32>(n)))
}

/// `to_world` in ray.wgsl: a point in an object's space moved to the world, with its bound.
fn to_world<T: Real>(world_from: &M4<T>, from_world: &M4<T>, local: Bounded<T>) -> Bounded<T> {
    let p = world_from.mul(local.p, c(1.0));
    let own = world_from.abs_mul(local.p.abs()) + world_from.abs_translation();
    let back = world_from.abs_mul(from_world.abs_mul(p.abs()) + from_world.abs_translation());
    Bounded {
        p,
        err: world_from.abs_mul(local.err) * (c::<T>(1.0) + gamma::<T>(3.0))
            + (own + back) * gamma::<T>(4.0)
            + own * data_gamma::<T>(8.0),
    }
}

/// `slab_point` in box.wgsl.
fn slab_point<T: Real>(
    method: Method,
    r: &Ray<T>,
    (t, axis, inside): (T, u32, bool),
    mins: V3<T>,
    maxs: V3<T>,
) -> Bounded<T> {
    let mut p = r.origin + r.dir * t;
    if method == Method::Lecture {
        return Bounded {
            p,
            err: V3::splat(c(0.0)),
        };
    }
    let mut err = (r.origin.abs() + (r.dir * t).abs()) * gamma::<T>(4.0);
    let far_side = (r.dir.get(axis) > c(0.0)) == inside;
    p.set(axis, if far_side { maxs.get(axis) } else { mins.get(axis) });
    err.set(axis, c(0.0));
    Bounded { p, err }
}

fn no_hit<T: Real>() -> Hit<T> {
    let zero = V3::splat(c(0.0));
    Hit {
        t: T::of_f32(T_FAR),
        p: zero,
        n: zero,
        uv: (c(0.0), c(0.0)),
        material: 0,
        face: 0,
        object: -1,
        inside: false,
        err: zero,
    }
}

/// `rays_traced`, and the primary ray's hit for [`PixelHit`].
struct Tally<T> {
    rays: u32,
    primary: Hit<T>,
}

// ---- scene.wgsl, in T ----

struct Light<T> {
    position: V3<T>,
    ambient: T,
    diffuse: T,
    specular: T,
    global_ambient: T,
}

struct Material<T> {
    color: V3<T>,
    texture: i32,
    ambient: T,
    diffuse: T,
    specular: T,
    shininess: T,
    base: T,
    reflect: T,
    refract: T,
    ior_ratio: T,
    pattern: u32,
    unlit: u32,
}

struct Sphere<T> {
    center: V3<T>,
    radius: T,
    material: u32,
}

struct OrientedBox<T> {
    world_from_box: M4<T>,
    box_from_world: M4<T>,
    mins: V3<T>,
    maxs: V3<T>,
    material: u32,
}

struct Plane<T> {
    world_from_plane: M4<T>,
    plane_from_world: M4<T>,
    width: T,
    depth: T,
    material: u32,
}

struct Room<T> {
    mins: V3<T>,
    maxs: V3<T>,
    material: u32,
}

/// The uniform's contents in `T`, the texture layers and the stage's features.
/// The scene in `T`, as the shader reads its uniform and its prelude's constants, and the
/// render's settings.
pub(super) struct CpuTracer<'a, T> {
    features: Features,
    method: Method,
    camera: M4<T>,
    light: Light<T>,
    materials: Vec<Material<T>>,
    spheres: Vec<Sphere<T>>,
    boxes: Vec<OrientedBox<T>>,
    planes: Vec<Plane<T>>,
    room: Option<Room<T>>,
    layers: &'a [RgbaImage],
    /// What the tracer binds when the scene has no images.
    white: RgbaImage,
    max_depth: u32,
    threshold: T,
    /// `STACK_SIZE`, as the tracer prepends it.
    stack_size: usize,
    /// `SAMPLE_GRID`, and the frame's seed for the jitter.
    grid: u32,
    seed: u32,
}

impl<'a, T: Real> CpuTracer<'a, T> {
    pub(super) fn new(
        features: Features,
        scene: &Scene,
        layers: &'a [RgbaImage],
        options: &Options,
    ) -> CpuTracer<'a, T> {
        let (o, stack_entries) = (&options.render, options.stack_entries);
        scene.check().unwrap_or_else(|e| panic!("{e}"));
        // Built from the uniform and the objects and materials the shader's prelude holds, so
        // that the reference sees what the shader sees.
        let u = scene.uniform(RenderParams::new(o.max_depth, o.threshold, SEED));
        let counts = scene.counts();
        let l = u.light;
        CpuTracer {
            features,
            method: o.method,
            camera: M4::from_mat4(u.camera.world_from_camera),
            light: Light {
                position: V3::from_vec3(l.position),
                ambient: T::of_f32(l.ambient),
                diffuse: T::of_f32(l.diffuse),
                specular: T::of_f32(l.specular),
                global_ambient: T::of_f32(l.global_ambient),
            },
            materials: scene.materials.iter().map(material).collect(),
            spheres: scene.spheres[..counts.spheres as usize]
                .iter()
                .map(|s| Sphere {
                    center: V3::from_vec3(s.center),
                    radius: T::of_f32(s.radius),
                    material: s.material,
                })
                .collect(),
            boxes: scene.boxes[..counts.boxes as usize]
                .iter()
                .map(|b| OrientedBox {
                    world_from_box: M4::from_mat4(b.world_from_box),
                    box_from_world: M4::from_mat4(b.box_from_world),
                    mins: V3::from_vec3(b.mins),
                    maxs: V3::from_vec3(b.maxs),
                    material: b.material,
                })
                .collect(),
            planes: scene.planes[..counts.planes as usize]
                .iter()
                .map(|p| Plane {
                    world_from_plane: M4::from_mat4(p.world_from_plane),
                    plane_from_world: M4::from_mat4(p.plane_from_world),
                    width: T::of_f32(p.width),
                    depth: T::of_f32(p.depth),
                    material: p.material,
                })
                .collect(),
            room: scene.room.map(|r| Room {
                mins: V3::from_vec3(r.mins),
                maxs: V3::from_vec3(r.maxs),
                material: r.material,
            }),
            layers,
            white: RgbaImage::from_pixel(1, 1, image::Rgba([255; 4])),
            max_depth: o.max_depth,
            threshold: T::of_f32(o.threshold),
            stack_size: match stack_entries {
                Some(entries) => entries,
                None if features.walk == Walk::Stack => {
                    let stack = raystages::shader::Features {
                        stack: true,
                        ..Default::default()
                    };
                    raystages::generated::stack_size(stack, scene, o.max_depth).max(1) as usize
                }
                None => 1,
            },
            grid: sample_grid(o.samples),
            seed: u.params.seed,
        }
    }

    fn material(&self, h: &Hit<T>) -> &Material<T> {
        &self.materials[h.material as usize]
    }

    // ---- main.wgsl ----

    /// One pixel: its samples' mean as the unorm store writes it, and the first sample's
    /// primary hit, with the rays of all its samples.
    pub(super) fn pixel(&self, px: u32, py: u32, width: u32, height: u32) -> ([u8; 4], PixelHit) {
        let mut tally = Tally {
            rays: 0,
            primary: no_hit(),
        };
        let mut color = V3::splat(c(0.0));
        for sy in 0..self.grid {
            for sx in 0..self.grid {
                let offset = self.sample_offset(px, py, sx, sy);
                color = color + self.raytrace(camera_ray(&self.camera, px, py, width, height, offset), &mut tally);
            }
        }
        let color = color / c::<T>(f64::from(self.grid * self.grid));
        let store = |x: T| (x.max(c(0.0)).min(c(1.0)) * c(255.0) + c(0.5)).floor().to_f64() as u8;
        let h = tally.primary;
        let hit = PixelHit {
            object: h.object,
            t: h.t.to_f64(),
            normal: h.n.to_f64(),
            rays: tally.rays,
        };
        ([store(color.x), store(color.y), store(color.z), 255], hit)
    }

    /// Where in the pixel sample (sx, sy) of the grid falls: a seeded random point in its stratum.
    fn sample_offset(&self, px: u32, py: u32, sx: u32, sy: u32) -> (T, T) {
        if self.grid == 1 {
            return (c(0.0), c(0.0));
        }
        let h = hash(hash(hash(px ^ self.seed) ^ py) ^ (sy * self.grid + sx));
        let jitter = |bits: u32| c::<T>(f64::from(bits)) / c(65536.0);
        let grid = c::<T>(f64::from(self.grid));
        (
            (c::<T>(f64::from(sx)) + jitter(h & 0xffff)) / grid,
            (c::<T>(f64::from(sy)) + jitter(h >> 16)) / grid,
        )
    }

    // ---- ray.wgsl ----

    fn trace(&self, r: &Ray<T>, tally: &mut Tally<T>) -> Hit<T> {
        let h = self.closest_hit(r);
        if tally.rays == 0 {
            tally.primary = h;
        }
        tally.rays += 1;
        h
    }

    /// Where a secondary or shadow ray starts: just off the surface at `h.p`, towards `side`
    /// (the unit normal on the side the new ray leaves from): the lecture's fixed `distance`,
    /// or past the hit point's error bound and one float further, as ray.wgsl does.
    pub(super) fn offset_origin(&self, h: &Hit<T>, side: V3<T>, distance: f64) -> V3<T> {
        const MIN_STEP: f64 = 1e-30;
        match self.method {
            Method::Lecture => h.p + side * c::<T>(distance),
            Method::Robust => {
                let moved = h.p + side * side.abs().dot(h.err).max(c(MIN_STEP));
                let ulp = moved.abs() * c::<T>(T::EPSILON);
                moved + V3::new(sign(side.x), sign(side.y), sign(side.z)) * ulp.max(V3::splat(c(MIN_STEP)))
            }
        }
    }

    // ---- world.wgsl, world_room.wgsl ----

    pub(super) fn closest_hit(&self, r: &Ray<T>) -> Hit<T> {
        let mut best = no_hit();
        self.hit_spheres(r, &mut best);
        self.hit_boxes(r, &mut best);
        if self.features.room {
            self.hit_planes(r, &mut best);
            self.hit_room(r, &mut best);
        }
        best
    }

    // ---- sphere.wgsl ----

    /// The closest root in front of the ray, or -1, and whether the ray starts inside.
    fn sphere_t(&self, r: &Ray<T>, s: &Sphere<T>) -> (T, bool) {
        let (t_near, t_far) = match self.method {
            Method::Lecture => {
                let oc = r.origin - s.center;
                let a = r.dir.dot(r.dir);
                let b = c::<T>(2.0) * r.dir.dot(oc);
                let cc = oc.dot(oc) - s.radius * s.radius;
                let disc = b * b - c::<T>(4.0) * a * cc;
                if disc < c(0.0) {
                    return (c(-1.0), false);
                }
                let root = disc.sqrt();
                ((-b - root) / (c::<T>(2.0) * a), (-b + root) / (c::<T>(2.0) * a))
            }
            Method::Robust => {
                // RTG ch. 7: the discriminant from the ray's closest approach (no b^2 - 4ac
                // cancellation), and the two roots without subtracting close numbers.
                let f = r.origin - s.center;
                let b = f.dot(r.dir);
                let cc = f.dot(f) - s.radius * s.radius;
                let g = f - r.dir * b;
                let disc = s.radius * s.radius - g.dot(g);
                if disc < c(0.0) {
                    return (c(-1.0), false);
                }
                let q = -(b + if b >= c(0.0) { disc.sqrt() } else { -disc.sqrt() });
                if q == c(0.0) {
                    return (c(-1.0), false);
                }
                let (t0, t1) = (cc / q, q);
                (t0.min(t1), t0.max(t1))
            }
        };
        if t_far < c(0.0) {
            return (c(-1.0), false);
        }
        let inside = t_near < c(0.0);
        (if inside { t_far } else { t_near }, inside)
    }

    fn hit_spheres(&self, r: &Ray<T>, best: &mut Hit<T>) {
        #[allow(clippy::approx_constant, reason = "sphere.wgsl's own PI, digit for digit")]
        const PI: f64 = 3.14159265358979;
        for (i, s) in self.spheres.iter().enumerate() {
            let (t, inside) = self.sphere_t(r, s);
            if t < c(0.0) || t >= best.t {
                continue;
            }
            let mut p = r.origin + r.dir * t;
            let mut n = (p - s.center).normalize();
            let mut err = V3::splat(c(0.0));
            if self.method == Method::Robust {
                // In the sphere's frame, back onto the sphere, as sphere.wgsl does.
                n = ((r.origin - s.center) + r.dir * t).normalize();
                let on_sphere = n * s.radius;
                p = s.center + on_sphere;
                err = on_sphere.abs() * gamma::<T>(6.0) + p.abs() * gamma::<T>(1.0);
            }
            let u = c::<T>(0.5) + (-n.z).atan2(n.x) / (c::<T>(2.0) * c(PI));
            let v = c::<T>(0.5) - (-n.y).asin() / c(PI);
            *best = Hit {
                t,
                p,
                n: if inside { -n } else { n },
                uv: (u, v),
                material: s.material,
                face: 0,
                object: OBJECT_SPHERE + i as i32,
                inside,
                err,
            };
        }
    }

    // ---- box.wgsl ----

    /// (t, axis, inside), t -1 for a miss.
    fn slab_t(&self, r: &Ray<T>, mins: V3<T>, maxs: V3<T>) -> (T, u32, bool) {
        const MISS: (f64, u32, bool) = (-1.0, 0, false);
        let (t_min, t_max) = match self.method {
            // A zero direction component divides by zero and relies on the result being +-inf.
            Method::Lecture => {
                let t_mins = (mins - r.origin) / r.dir;
                let t_maxs = (maxs - r.origin) / r.dir;
                (t_mins.min(t_maxs), t_mins.max(t_maxs))
            }
            Method::Robust => {
                // Axis by axis; box.wgsl does the same with vector selects (a loop over the axes
                // is slow there), with the same values.
                let mut lo = [c::<T>(0.0); 3];
                let mut hi = [c::<T>(0.0); 3];
                for axis in 0..3 {
                    let (o, d) = (r.origin.get(axis), r.dir.get(axis));
                    let (min, max) = (mins.get(axis), maxs.get(axis));
                    let i = axis as usize;
                    if d.abs() < c(1e-30) {
                        // Parallel to this slab: inside it for every t, or never.
                        if o < min || o > max {
                            return (c(MISS.0), MISS.1, MISS.2);
                        }
                        (lo[i], hi[i]) = (T::of_f32(-T_FAR), T::of_f32(T_FAR));
                    } else {
                        let (a, b) = ((min - o) / d, (max - o) / d);
                        (lo[i], hi[i]) = (a.min(b), a.max(b));
                    }
                }
                (V3::new(lo[0], lo[1], lo[2]), V3::new(hi[0], hi[1], hi[2]))
            }
        };
        let t_near = t_min.x.max(t_min.y).max(t_min.z);
        let t_far = t_max.x.min(t_max.y).min(t_max.z);
        if t_near >= t_far || t_far < c(0.0) {
            return (c(MISS.0), MISS.1, MISS.2);
        }
        let inside = t_near < c(0.0);
        let t = if inside { t_far } else { t_near };
        let slabs = if inside { t_max } else { t_min };
        let axis = if t == slabs.x {
            0
        } else if t == slabs.y {
            1
        } else {
            2
        };
        (t, axis, inside)
    }

    // ---- aligned.wgsl, oriented.wgsl ----

    fn hit_boxes(&self, r: &Ray<T>, best: &mut Hit<T>) {
        for (i, b) in self.boxes.iter().enumerate() {
            // Aligned boxes test the world ray; oriented ones move it into box space first
            // (the direction not renormalised, so that t is the same in both spaces).
            let local = if self.features.oriented {
                Ray {
                    origin: b.box_from_world.mul(r.origin, c(1.0)),
                    dir: b.box_from_world.mul(r.dir, c(0.0)),
                }
            } else {
                *r
            };
            let slab = self.slab_t(&local, b.mins, b.maxs);
            let (t, axis, inside) = slab;
            if t < c(0.0) || t >= best.t {
                continue;
            }
            let p_local = slab_point(self.method, &local, slab, b.mins, b.maxs);
            let (p, n) = if self.features.oriented {
                let n = b.box_from_world.transpose_mul(slab_normal(axis, local.dir)).normalize();
                let p = match self.method {
                    Method::Lecture => Bounded {
                        p: r.origin + r.dir * t,
                        err: V3::splat(c(0.0)),
                    },
                    Method::Robust => to_world(&b.world_from_box, &b.box_from_world, p_local),
                };
                (p, n)
            } else {
                (p_local, slab_normal(axis, r.dir))
            };
            *best = Hit {
                t,
                p: p.p,
                err: p.err,
                n,
                uv: box_uv(p_local.p, b.mins, b.maxs, axis),
                material: b.material,
                face: axis,
                object: OBJECT_BOX + i as i32,
                inside,
            };
        }
    }

    // ---- plane.wgsl ----

    fn hit_planes(&self, r: &Ray<T>, best: &mut Hit<T>) {
        for (i, pl) in self.planes.iter().enumerate() {
            let o = pl.plane_from_world.mul(r.origin, c(1.0));
            let d = pl.plane_from_world.mul(r.dir, c(0.0));
            let parallel = match self.method {
                Method::Lecture => d.y == c(0.0),
                Method::Robust => d.y.abs() < c(1e-30),
            };
            if parallel {
                continue;
            }
            let t = -o.y / d.y;
            if t <= c(0.0) || t >= best.t {
                continue;
            }
            let q = o + d * t;
            let half = c::<T>(0.5);
            if q.x.abs() > half * pl.width || q.z.abs() > half * pl.depth {
                continue;
            }
            let n_local = V3::new(c(0.0), -sign(d.y), c(0.0));
            let n = pl.plane_from_world.transpose_mul(n_local).normalize();
            let extent = pl.width.max(pl.depth);
            let uv = ((q.x + half * pl.width) / extent, (q.z + half * pl.depth) / extent);
            let p = match self.method {
                Method::Lecture => Bounded {
                    p: r.origin + r.dir * t,
                    err: V3::splat(c(0.0)),
                },
                Method::Robust => {
                    let err = (o.abs() + (d * t).abs()) * gamma::<T>(4.0);
                    let local = Bounded {
                        p: V3::new(q.x, c(0.0), q.z),
                        err: V3::new(err.x, c(0.0), err.z),
                    };
                    to_world(&pl.world_from_plane, &pl.plane_from_world, local)
                }
            };
            *best = Hit {
                t,
                p: p.p,
                err: p.err,
                n,
                uv,
                material: pl.material,
                face: 0,
                object: OBJECT_PLANE + i as i32,
                inside: false,
            };
        }
    }

    // ---- room.wgsl ----

    fn hit_room(&self, r: &Ray<T>, best: &mut Hit<T>) {
        let Some(room) = &self.room else {
            return;
        };
        let slab = self.slab_t(r, room.mins, room.maxs);
        let (t, axis, inside) = slab;
        if t < c(0.0) || !inside || t >= best.t {
            return;
        }
        let Bounded { p, err } = slab_point(self.method, r, slab, room.mins, room.maxs);
        let n = slab_normal(axis, r.dir);
        let face = 2 * axis + u32::from(n.get(axis) < c(0.0));
        let q = (p - room.mins) / (room.maxs - room.mins);
        let one = c::<T>(1.0);
        let uv = match face {
            0 => (q.z, q.y),
            1 => (one - q.z, q.y),
            2 => (q.x, q.z),
            3 => (q.x, one - q.z),
            4 => (one - q.x, q.y),
            _ => (q.x, q.y),
        };
        let half = c::<T>(0.5) / c(f64::from(raystages::assets::LAYER_SIZE));
        let uv = (uv.0.max(half).min(one - half), uv.1.max(half).min(one - half));
        *best = Hit {
            t,
            p,
            n,
            uv,
            material: room.material,
            face,
            object: OBJECT_ROOM,
            inside: true,
            err,
        };
    }

    // ---- color.wgsl, texture.wgsl ----

    fn albedo(&self, h: &Hit<T>) -> V3<T> {
        let m = self.material(h);
        if !self.features.texture {
            return m.color;
        }
        match m.pattern {
            scene::PATTERN_TEXTURE => self.texel(h.uv, m.texture),
            scene::PATTERN_CHECKER => {
                let cell = ((c::<T>(24.0) * h.uv.0).floor(), (c::<T>(24.0) * h.uv.1).floor());
                // WGSL's float % truncates, as Rust's does.
                V3::splat((cell.0 + cell.1) % c(2.0))
            }
            scene::PATTERN_ROOM_FACES => self.texel(h.uv, m.texture + h.face as i32),
            _ => m.color,
        }
    }

    /// `textureSampleLevel` at level 0 with a bilinear, repeating sampler, at (u, 1 - v): v runs
    /// up the image as in GL, while an image's first row is its top.
    fn texel(&self, uv: (T, T), layer: i32) -> V3<T> {
        let image = if self.layers.is_empty() {
            &self.white
        } else {
            &self.layers[layer.clamp(0, self.layers.len() as i32 - 1) as usize]
        };
        let (w, h) = image.dimensions();
        // Texel centres sit at half-integers; the two neighbours wrap around the edges.
        let axis = |s: T, size: u32| {
            let x = s * c(f64::from(size)) - c(0.5);
            let x0 = x.floor();
            let i0 = (x0.to_f64() as i64).rem_euclid(i64::from(size));
            (i0 as u32, ((i0 + 1) % i64::from(size)) as u32, x - x0)
        };
        let (x0, x1, fx) = axis(uv.0, w);
        let (y0, y1, fy) = axis(c::<T>(1.0) - uv.1, h);
        // Rgba8Unorm reads a byte b as b / 255.
        let at = |x: u32, y: u32| {
            let p = image.get_pixel(x, y).0;
            let unorm = |b: u8| c::<T>(f64::from(b)) / c(255.0);
            V3::new(unorm(p[0]), unorm(p[1]), unorm(p[2]))
        };
        let lerp = |a: V3<T>, b: V3<T>, f: T| a + (b - a) * f;
        lerp(lerp(at(x0, y0), at(x1, y0), fx), lerp(at(x0, y1), at(x1, y1), fx), fy)
    }

    // ---- flat.wgsl, phong.wgsl ----

    fn shade(&self, r: &Ray<T>, h: &Hit<T>) -> V3<T> {
        if self.features.phong {
            self.lighting(r, h) * self.albedo(h)
        } else {
            self.albedo(h)
        }
    }

    fn lighting(&self, r: &Ray<T>, h: &Hit<T>) -> V3<T> {
        let m = self.material(h);
        if m.unlit != 0 {
            return V3::splat(c(1.0));
        }
        let light = &self.light;
        let mut ads = light.global_ambient + light.ambient * m.ambient;
        if self.light_visible(h) {
            let to_light = (light.position - h.p).normalize();
            let mirrored = reflect(-to_light, h.n);
            let cos_theta = to_light.dot(h.n);
            let cos_phi = (-r.dir).dot(mirrored);
            ads = ads + light.diffuse * m.diffuse * cos_theta.max(c(0.0));
            ads = ads + light.specular * m.specular * cos_phi.max(c(0.0)).powf(m.shininess);
        }
        V3::splat(ads)
    }

    // ---- unshadowed.wgsl, shadow.wgsl ----

    fn light_visible(&self, h: &Hit<T>) -> bool {
        if !self.features.shadow {
            return true;
        }
        let to_light = self.light.position - h.p;
        if self.method == Method::Robust && h.n.dot(to_light) <= c(0.0) {
            return false;
        }
        let dir = to_light.normalize();
        let shadow_ray = Ray {
            origin: self.offset_origin(h, h.n, 0.01),
            dir,
        };
        let blocker = self.closest_hit(&shadow_ray);
        blocker.object < 0 || blocker.t >= to_light.length()
    }

    // ---- trace.wgsl, reflect.wgsl, refract.wgsl, stack.wgsl ----

    fn raytrace(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        match self.features.walk {
            Walk::Trace => self.raytrace_trace(r, tally),
            Walk::Reflect => self.raytrace_reflect(r, tally),
            Walk::Refract => self.raytrace_refract(r, tally),
            Walk::Stack => self.raytrace_stack(r, tally),
        }
    }

    fn raytrace_trace(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        self.shade(&r, &h)
    }

    fn raytrace_reflect(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        if self.material(&h).reflect == c(0.0) {
            return self.shade(&r, &h);
        }
        let dir = reflect(r.dir, h.n);
        let mirror_ray = Ray {
            origin: self.offset_origin(&h, h.n, 0.001),
            dir,
        };
        self.lighting(&r, &h) * self.raytrace_trace(mirror_ray, tally)
    }

    fn raytrace_refract(&self, r: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        let h = self.trace(&r, tally);
        if h.object < 0 {
            return V3::splat(c(0.0));
        }
        let m = self.material(&h);
        if m.refract == c(0.0) {
            return self.shade(&r, &h);
        }
        let dir = bend(r.dir, h.n, m.ior_ratio);
        let in_ray = Ray {
            origin: self.offset_origin(&h, -h.n, 0.001),
            dir,
        };
        let exit = self.trace(&in_ray, tally);
        // The book's second-level miss is white.
        if exit.object < 0 {
            return V3::splat(c(1.0));
        }
        let dir = bend(in_ray.dir, exit.n, c::<T>(1.0) / m.ior_ratio);
        let out_ray = Ray {
            origin: self.offset_origin(&exit, -exit.n, 0.001),
            dir,
        };
        let color = self.raytrace_trace(out_ray, tally);
        // The shader's m.refract x lighting x m.refract x lighting x color, grouped the same way
        // (a scalar times a vector is the same either way round).
        self.lighting(&r, &h) * m.refract * m.refract * self.lighting(&in_ray, &exit) * color
    }

    /// The weighted walk of the whole ray tree, depth first: see `stack.wgsl`. The ray being
    /// traced is `e`; only a refracted sibling left for later waits in `stack`.
    fn raytrace_stack(&self, primary: Ray<T>, tally: &mut Tally<T>) -> V3<T> {
        struct Pending<T> {
            ray: Ray<T>,
            weight: V3<T>,
            depth: u32,
        }
        let mut stack = Vec::with_capacity(self.stack_size);
        let mut e = Pending {
            ray: primary,
            weight: V3::splat(c(1.0)),
            depth: 1,
        };
        let mut color = V3::splat(c(0.0));
        loop {
            let mut next = None;
            let h = self.trace(&e.ray, tally);
            if h.object >= 0 {
                let m = self.material(&h);
                let w = e.weight * self.lighting(&e.ray, &h);
                if m.base != c(0.0) {
                    color = color + w * m.base * self.albedo(&h);
                }
                if e.depth < self.max_depth {
                    let mut reflect_weight = w * m.reflect;
                    let mut refracted = None;
                    if m.refract != c(0.0) {
                        let ratio = if h.inside {
                            c::<T>(1.0) / m.ior_ratio
                        } else {
                            m.ior_ratio
                        };
                        let t = refract(e.ray.dir, h.n, ratio);
                        if t.dot(t) == c(0.0) {
                            // Total internal reflection: the refracted share goes to the mirror ray.
                            reflect_weight = reflect_weight + w * m.refract;
                        } else if self.worth_tracing(w * m.refract) {
                            refracted = Some(Pending {
                                ray: Ray {
                                    origin: self.offset_origin(&h, -h.n, 0.001),
                                    dir: t.normalize(),
                                },
                                weight: w * m.refract,
                                depth: e.depth + 1,
                            });
                        }
                    }
                    // The mirror ray is traced next and the refracted one waits, if there are both.
                    if self.worth_tracing(reflect_weight) {
                        next = Some(Pending {
                            ray: Ray {
                                origin: self.offset_origin(&h, h.n, 0.001),
                                dir: reflect(e.ray.dir, h.n),
                            },
                            weight: reflect_weight,
                            depth: e.depth + 1,
                        });
                        if let Some(r) = refracted
                            && stack.len() < self.stack_size
                        {
                            stack.push(r);
                        }
                    } else {
                        next = refracted;
                    }
                }
            }
            match next.or_else(|| stack.pop()) {
                Some(n) => e = n,
                None => break,
            }
        }
        color
    }

    fn worth_tracing(&self, weight: V3<T>) -> bool {
        weight.x.max(weight.y).max(weight.z) > self.threshold
    }
}

/// `hash` (main.wgsl): the "lowbias32" integer hash.
fn hash(x: u32) -> u32 {
    let mut h = x;
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    h
}

// ---- camera.wgsl ----

/// `primary_ray`, `offset` in pixels from the pixel's corner.
pub(super) fn camera_ray<T: Real>(m: &M4<T>, px: u32, py: u32, width: u32, height: u32, offset: (T, T)) -> Ray<T> {
    let w = c::<T>(f64::from(width));
    let h = c::<T>(f64::from(height));
    // The lecture's mapping has no half-pixel offset; row 0 is the top, so y counts up from the
    // last row; x is scaled by the aspect ratio.
    let x = (c::<T>(2.0) * (c::<T>(f64::from(px)) + offset.0) / w - c(1.0)) * (w / h);
    let y = c::<T>(2.0) * (c::<T>(f64::from(height - 1 - py)) + offset.1) / h - c(1.0);
    Ray {
        origin: m.mul(V3::splat(c(0.0)), c(1.0)),
        dir: m.mul(V3::new(x, y, c(-1.0)), c(0.0)).normalize(),
    }
}

/// `slab_normal` (box.wgsl): the face's normal, against the direction along the slab's axis.
fn slab_normal<T: Real>(axis: u32, dir: V3<T>) -> V3<T> {
    let mut n = [c::<T>(0.0); 3];
    n[axis as usize] = -sign(dir.get(axis));
    V3::new(n[0], n[1], n[2])
}

/// `box_uv` (box.wgsl): the lecture's per-face texture coordinates, from the box-space point.
fn box_uv<T: Real>(p: V3<T>, mins: V3<T>, maxs: V3<T>, axis: u32) -> (T, T) {
    let size = maxs - mins;
    let s = (p - mins) / size.x.max(size.y).max(size.z);
    match axis {
        0 => (s.z, s.y),
        1 => (s.z, s.x),
        _ => (s.y, s.x),
    }
}

/// `bend` (refract.wgsl): the refracted direction, or the mirrored one under total internal
/// reflection.
fn bend<T: Real>(d: V3<T>, n: V3<T>, ratio: T) -> V3<T> {
    let t = refract(d, n, ratio);
    if t.dot(t) == c(0.0) {
        return reflect(d, n);
    }
    t.normalize()
}

fn material<T: Real>(m: &scene::Material) -> Material<T> {
    let f = T::of_f32;
    Material {
        color: V3::from_vec3(m.color),
        texture: m.texture,
        ambient: f(m.ambient),
        diffuse: f(m.diffuse),
        specular: f(m.specular),
        shininess: f(m.shininess),
        base: f(m.base),
        reflect: f(m.reflect),
        refract: f(m.refract),
        ior_ratio: f(m.ior_ratio),
        pattern: m.pattern,
        unlit: m.unlit,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Past the critical angle (41.8 degrees out of glass of n = 1.5) `refract` gives the zero
    /// vector, and `bend`, as refract.wgsl's, mirrors the ray instead: a finite unit direction
    /// leaving on the side it came from. Below it, the ray is bent, not mirrored.
    #[test]
    fn bend_mirrors_past_the_critical_angle() {
        let n = V3::<f64>::new(0.0, 0.0, 1.0);
        let at = |degrees: f64| {
            let a = degrees.to_radians();
            V3::<f64>::new(a.sin(), 0.0, -a.cos())
        };
        let out_of_glass = 1.0 / f64::from(raystages::scenes::GLASS_IOR_RATIO);
        let past = bend(at(50.0), n, out_of_glass);
        assert_eq!(
            refract(at(50.0), n, out_of_glass).dot(refract(at(50.0), n, out_of_glass)),
            0.0
        );
        assert!((past.length() - 1.0).abs() < 1e-12, "a unit direction: {past:?}");
        let mirrored = reflect(at(50.0), n);
        assert!((past - mirrored).length() < 1e-12, "mirrored: {past:?}");
        assert!(past.z > 0.0, "it leaves on the side it came from");
        let below = bend(at(30.0), n, out_of_glass);
        assert!(
            below.z < 0.0 && (below.length() - 1.0).abs() < 1e-12,
            "bent through: {below:?}"
        );
    }
}
