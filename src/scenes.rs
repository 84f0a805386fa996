//! The lecture's scenes, one function per book program, with the values read from the book's
//! chapter-16 programs. Several stages trace the same scene with a new
//! shader, so the scenes live here, where the stages, tests, benchmarks and the reference tracer
//! all reach them.

use glam::{Vec3, vec3};

use crate::scene::{Material, Scene};
use crate::sky::SKY_FACES;
use crate::stage::SceneChoice;

const RED: Vec3 = vec3(1.0, 0.0, 0.0);
const GREEN: Vec3 = vec3(0.0, 1.0, 0.0);
const CYAN: Vec3 = vec3(0.25, 1.0, 1.0);

/// The sphere of Programs 16.2-16.6: radius 2.5 at (1, 0, -3).
pub const LECTURE_SPHERE: (Vec3, f32) = (vec3(1.0, 0.0, -3.0), 2.5);

/// Half the side of the room (sky box) of Programs 16.7-16.13: it spans -20..20 on each axis.
pub const ROOM_HALF: f32 = 20.0;

/// n1/n2 going from air into the book's glass (n = 1.5), as the book writes it.
pub const GLASS_IOR_RATIO: f32 = 0.66667;

/// A white glass surface showing `reflect` x the mirror ray and `refract` x the refracted ray.
fn glass_material(reflect: f32, refract: f32) -> Material {
    Material::lecture(Vec3::ONE)
        .weights(0.0, reflect, refract)
        .ior_ratio(GLASS_IOR_RATIO)
}

fn lecture_sphere(s: &mut Scene, material: u32) {
    let (center, radius) = LECTURE_SPHERE;
    s.sphere(center, radius, material);
}

/// Program 16.2's scene, as stages 2-4 offer it.
pub const SPHERE_AND_BOX: SceneChoice = SceneChoice {
    name: "lecture",
    about: "a red sphere and a green box",
    build: program_16_2,
    depth: 1,
};

/// Program 16.2: a red sphere and a green axis-aligned box. Stages 3 and 4 light and shadow
/// the same scene; flat shading ignores the materials' lighting terms.
pub fn program_16_2() -> Scene {
    let mut s = Scene::lecture();
    let red = s.material(Material::lecture(RED));
    let green = s.material(Material::lecture(GREEN));
    lecture_sphere(&mut s, red);
    s.aabb(vec3(-2.0, -2.0, 0.0), vec3(-0.5, 1.0, 2.0), green);
    s
}

/// Program 16.5: the box is centred on its own origin, then rotated and moved.
pub fn program_16_5() -> Scene {
    let mut s = Scene::lecture();
    let red = s.material(Material::lecture(RED));
    let green = s.material(Material::lecture(GREEN));
    lecture_sphere(&mut s, red);
    oriented_box(&mut s, green);
    s
}

fn oriented_box(s: &mut Scene, material: u32) {
    s.oriented_box(
        vec3(-0.5, -0.5, -1.0),
        vec3(0.5, 0.5, 1.0),
        vec3(-1.0, -0.5, 1.0),
        vec3(10.0, 70.0, 55.0),
        material,
    );
}

/// Program 16.6: Program 16.5's geometry with an earth on the sphere and bricks on the box.
pub fn program_16_6() -> Scene {
    let mut s = Scene::lecture();
    let earth = s.texture("earth.png");
    let brick = s.texture("brick.png");
    let earth = s.material(Material::lecture(RED).textured(earth));
    let brick = s.material(Material::lecture(GREEN).textured(brick));
    lecture_sphere(&mut s, earth);
    oriented_box(&mut s, brick);
    s
}

/// The sky box and the lit checkerboard floor of Programs 16.7-16.8, which stages 7-9 share.
fn sky_and_floor(s: &mut Scene, floor_y: f32) {
    let first = s.texture(SKY_FACES[0]);
    for face in &SKY_FACES[1..] {
        s.texture(face);
    }
    let sky = s.material(Material::sky(first));
    s.room(ROOM_HALF, sky);
    let checker = s.material(Material::lecture(Vec3::ONE).checker());
    s.plane(vec3(0.0, floor_y, -2.0), Vec3::ZERO, 12.0, 8.0, checker);
}

/// Programs 16.7-16.8: Program 16.6 inside a sky box, over a checkerboard floor.
pub fn program_16_8() -> Scene {
    let mut s = program_16_6();
    sky_and_floor(&mut s, -2.5);
    s
}

/// Program 16.9: a small earth, and a mirror box that shows what one reflected ray sees.
pub fn program_16_9() -> Scene {
    let mut s = Scene::lecture();
    let earth = s.texture("earth.png");
    let earth = s.material(Material::lecture(RED).textured(earth));
    let mirror = s.material(Material::lecture(Vec3::ONE).weights(0.0, 1.0, 0.0));
    s.sphere(vec3(0.5, 0.2, 3.0), 0.8, earth);
    s.oriented_box(
        vec3(-0.75, -0.75, -1.5),
        vec3(0.75, 0.75, 1.5),
        vec3(-1.5, 0.5, 1.0),
        vec3(110.0, 25.0, -20.0),
        mirror,
    );
    sky_and_floor(&mut s, -2.5);
    s
}

/// Program 16.10: a glass sphere (in at [`GLASS_IOR_RATIO`], out at its reciprocal, each interface 2 x its
/// lighting) in front of a brick box; every material's diffuse is 0.9.
pub fn program_16_10() -> Scene {
    let mut s = Scene::lecture();
    let brick = s.texture("brick.png");
    let glass = s.material(glass_material(0.0, 2.0));
    let brick = s.material(Material::lecture(GREEN).textured(brick));
    s.sphere(vec3(0.5, 0.1, 3.2), 0.8, glass);
    s.oriented_box(
        vec3(-0.75, -0.75, -1.5),
        vec3(0.75, 0.75, 1.5),
        vec3(-0.2, 0.3, 0.5),
        vec3(90.0, 25.0, -20.0),
        brick,
    );
    sky_and_floor(&mut s, -2.5);
    for m in &mut s.materials {
        *m = m.diffuse(0.9);
    }
    s
}

/// Programs 16.11-16.12: a glass sphere that reflects and refracts (lighting x (0.3 reflected +
/// 2.0 refracted)), an ice box (lighting x (0.5 reflected + ice)), a lit cyan room and a
/// checkerboard floor; light at (-3, 4, 3.5), diffuse 0.9. The book traces 4 levels deep.
pub fn program_16_12() -> Scene {
    let mut s = Scene::lecture();
    s.light.position = vec3(-3.0, 4.0, 3.5);
    let ice = s.texture("ice.png");
    let glass = s.material(glass_material(0.3, 2.0));
    let ice = s.material(Material::lecture(Vec3::ONE).textured(ice).weights(1.0, 0.5, 0.0));
    let room = s.material(Material::lecture(CYAN));
    let checker = s.material(Material::lecture(Vec3::ONE).checker());
    s.sphere(vec3(0.7, 0.2, 2.0), 1.2, glass);
    s.oriented_box(
        vec3(-0.25, -0.8, -0.25),
        vec3(0.25, 0.8, 0.25),
        vec3(-0.75, -0.2, 3.4),
        vec3(0.0, 70.0, 0.0),
        ice,
    );
    s.room(ROOM_HALF, room);
    s.plane(vec3(0.0, -1.0, -2.0), Vec3::ZERO, 12.0, 16.0, checker);
    for m in &mut s.materials {
        *m = m.diffuse(0.9);
    }
    s
}

/// Program 16.13: the hall of mirrors, with the values of the book's code. Two facing white
/// mirrors (reflectivity 0.9, shininess 100) around a small red sphere, in a cyan room. Every
/// object but the room shows 1.5 x mix(its colour, reflected, reflectivity) x lighting: the
/// mirrors 1.5 x (0.1 colour + 0.9 reflected), the sphere (reflectivity 0) 1.5 x its colour.
/// The light at (-2, 2, 3) has ambient 0.4; the sphere and mirrors have ambient 0.5 and diffuse
/// 0.9, the room ambient 0.2 and diffuse 0.9. The camera is at z 3.7, between the mirrors; the
/// book traces 14 deep.
pub fn program_16_13() -> Scene {
    let mut s = Scene::lecture();
    s.camera.world_from_camera = glam::Mat4::from_translation(vec3(0.0, 0.0, 3.7));
    s.light.position = vec3(-2.0, 2.0, 3.0);
    s.light.ambient = 0.4;
    let shown = |m: Material| m.ambient(0.5).diffuse(0.9);
    let red = s.material(shown(Material::lecture(RED)).weights(1.5, 0.0, 0.0));
    let mirror = s.material(
        shown(Material::lecture(Vec3::ONE))
            .shininess(100.0)
            .weights(1.5 * 0.1, 1.5 * 0.9, 0.0),
    );
    let room = s.material(Material::lecture(CYAN).diffuse(0.9));
    s.sphere(vec3(0.0, -0.33, 3.3), 0.25, red);
    s.plane(vec3(0.0, 0.0, 3.8), vec3(90.0, -1.0, 0.0), 4.0, 4.0, mirror);
    s.plane(vec3(0.0, 0.0, 3.1), vec3(92.0, 0.0, 0.0), 0.8, 0.8, mirror);
    s.room(ROOM_HALF, room);
    s
}

/// The lecture's figure of three spheres (it gives no numbers; these are ours): reflective only
/// (left), refractive only (middle) and both (right), over the checkerboard in the sky box.
pub fn three_spheres() -> Scene {
    let mut s = Scene::lecture();
    let mirror = s.material(Material::lecture(Vec3::ONE).weights(0.0, 1.0, 0.0));
    let glass = s.material(glass_material(0.0, 2.0));
    let both = s.material(glass_material(0.3, 2.0));
    for (x, m) in [(-1.6, mirror), (0.0, glass), (1.6, both)] {
        s.sphere(vec3(x, 0.0, 1.5), 0.7, m);
    }
    sky_and_floor(&mut s, -1.0);
    s
}

/// The lecture's figure of stars seen through two transparent cubes (no numbers given; these
/// are ours): each cube bends the ray going in and coming out, so a star behind both takes
/// 5 rays. The cubes are unlit, pass 90% of what they see and add a faint blue at each face, so
/// that they show against the night.
pub fn two_cubes() -> Scene {
    let mut s = Scene::lecture();
    let stars = s.texture("stars.png");
    let sky = s.material(Material {
        unlit: 1,
        ..Material::lecture(Vec3::ONE).textured(stars)
    });
    let tint = vec3(0.3, 0.5, 1.0);
    let clear = s.material(Material {
        unlit: 1,
        ..Material::lecture(tint)
            .weights(0.06, 0.0, 0.9)
            .ior_ratio(GLASS_IOR_RATIO)
    });
    s.oriented_box(
        Vec3::splat(-0.6),
        Vec3::splat(0.6),
        vec3(0.5, 0.25, 2.0),
        vec3(15.0, 30.0, 0.0),
        clear,
    );
    s.oriented_box(
        Vec3::splat(-1.3),
        Vec3::splat(1.3),
        vec3(-1.5, -0.5, -1.0),
        vec3(-20.0, -25.0, 10.0),
        clear,
    );
    s.room(ROOM_HALF, sky);
    s
}
