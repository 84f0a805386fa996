//! Far away and small (`--far D`, `--scale S`): the whole scene, its camera and light too, moved
//! D scene sizes from where it is along one direction off the axes, and scaled by S about its
//! centre. The picture is the same scene seen the same way; what changes is the numbers f32 holds,
//! and where the lecture's formulas stop coping with them.

use glam::{DVec3, Mat3, Mat4, Vec3};
use image::RgbaImage;

use crate::scene::Scene;

/// Where a scene is put: `far` scene sizes along [`DIRECTION`], scaled by `scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub far: f64,
    pub scale: f64,
}

/// Off every axis and every diagonal, so that no coordinate stays small as the scene moves.
pub const DIRECTION: [f64; 3] = [370.0, -130.0, 210.0];

/// The ranges `--far` and `--scale` take, and the window's keys and the page's sliders step
/// through by factors of 10.
pub const FAR_MAX: f64 = 1e7;
pub const SCALE_MIN: f64 = 1e-4;
pub const SCALE_MAX: f64 = 1e4;

/// The stops of the page's sliders, and of the keys from home: 0 and 1 to 1e7 scene sizes, and
/// 1e-4 to 1e4 times the size, by factors of 10.
pub fn far_stops() -> Vec<f64> {
    std::iter::once(0.0).chain((0..=7).map(|k| 10f64.powi(k))).collect()
}

pub fn scale_stops() -> Vec<f64> {
    (-4..=4).map(|k| format!("1e{k}").parse().expect("a number")).collect()
}

/// A pixel "differs" from the scene at home when a channel is off by more than this (of 255).
pub const MOVED_CHANNEL: u8 = 2;

impl Default for Placement {
    fn default() -> Self {
        Placement::HOME
    }
}

impl Placement {
    /// The scene where the stage builds it.
    pub const HOME: Placement = Placement { far: 0.0, scale: 1.0 };

    pub fn is_home(self) -> bool {
        self == Placement::HOME
    }

    /// F: ten times farther (from home, one scene size).
    pub fn farther(self) -> Placement {
        let far = if self.far == 0.0 { 1.0 } else { tenfold(self.far, 1) };
        Placement {
            far: far.min(FAR_MAX),
            ..self
        }
    }

    /// N: ten times nearer, and home from one scene size.
    pub fn nearer(self) -> Placement {
        let far = if self.far <= 1.0 { 0.0 } else { tenfold(self.far, -1) };
        Placement { far, ..self }
    }

    /// + and -: ten times bigger or smaller, within the range.
    pub fn scaled(self, up: bool) -> Placement {
        let scale = tenfold(self.scale, if up { 1 } else { -1 });
        Placement {
            scale: scale.clamp(SCALE_MIN, SCALE_MAX),
            ..self
        }
    }

    /// "far 1e5, scale 0.01", as the title and the headless line say it.
    pub fn describe(self) -> String {
        format!("far {}, scale {}", as_written(self.far), as_written(self.scale))
    }

    /// The scene's centre, which the scale keeps, and the move, in f64 (the page places the
    /// camera and the light with these, as [`Scene::placed`] does).
    pub fn centre_and_offset(self, scene: &Scene) -> (DVec3, DVec3) {
        let map = self.map(scene);
        (map.centre, map.offset)
    }

    /// The map from the scene at home to the scene here.
    fn map(self, scene: &Scene) -> PlacementMap {
        let (centre, size) = extent(scene);
        let direction = DVec3::from_array(DIRECTION).normalize();
        PlacementMap {
            centre,
            scale: self.scale,
            offset: direction * (self.far * size),
        }
    }
}

/// `x` times 10^`by`, kept exact where `x` is a power of ten (so that stepping up and back lands
/// on the same value).
fn tenfold(x: f64, by: i32) -> f64 {
    let power = x.log10().round();
    if format!("1e{power}").parse() == Ok(x) {
        format!("1e{}", power as i32 + by).parse().expect("a number")
    } else {
        x * 10f64.powi(by)
    }
}

/// A number as the user would write it: "0", "1", "0.01", "1e5".
pub fn as_written(x: f64) -> String {
    if x != 0.0 && !(1e-2..1e3).contains(&x) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `--far`'s value: scene sizes from home, 0 to [`FAR_MAX`].
pub fn parse_far(s: &str) -> Result<f64, String> {
    let far: f64 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if (0.0..=FAR_MAX).contains(&far) {
        Ok(far)
    } else {
        Err(format!(
            "{s} is outside 0 to 1e7 (scene sizes from where the stage puts it)"
        ))
    }
}

/// `--scale`'s value: [`SCALE_MIN`] to [`SCALE_MAX`].
pub fn parse_scale(s: &str) -> Result<f64, String> {
    let scale: f64 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if (SCALE_MIN..=SCALE_MAX).contains(&scale) {
        Ok(scale)
    } else {
        Err(format!("{s} is outside 1e-4 to 1e4 (times the stage's size)"))
    }
}

/// The scene's centre and size: the middle and the longest side of the box around its objects
/// (not the room, which is the backdrop).
pub fn extent(scene: &Scene) -> (DVec3, f64) {
    let corners = |m: Mat4, lo: Vec3, hi: Vec3| {
        (0..8).map(move |i| {
            let pick = |k: usize| if i >> k & 1 == 0 { lo[k] } else { hi[k] };
            m.as_dmat4()
                .transform_point3(DVec3::new(pick(0).into(), pick(1).into(), pick(2).into()))
        })
    };
    let points: Vec<DVec3> = scene
        .spheres
        .iter()
        .flat_map(|s| corners(Mat4::IDENTITY, s.center - s.radius, s.center + s.radius))
        .chain(
            scene
                .boxes
                .iter()
                .flat_map(|b| corners(b.world_from_box, b.mins, b.maxs)),
        )
        .chain(scene.planes.iter().flat_map(|p| {
            let half = Vec3::new(0.5 * p.width, 0.0, 0.5 * p.depth);
            corners(p.world_from_plane, -half, half)
        }))
        .collect();
    if points.is_empty() {
        return (DVec3::ZERO, 1.0);
    }
    let lo = points.iter().fold(DVec3::INFINITY, |a, &p| a.min(p));
    let hi = points.iter().fold(DVec3::NEG_INFINITY, |a, &p| a.max(p));
    (0.5 * (lo + hi), (hi - lo).max_element())
}

/// p -> centre + scale (p - centre) + offset, in f64, rounded to f32 once.
struct PlacementMap {
    centre: DVec3,
    scale: f64,
    offset: DVec3,
}

impl PlacementMap {
    fn point(&self, p: Vec3) -> Vec3 {
        (self.centre + (p.as_dvec3() - self.centre) * self.scale + self.offset).as_vec3()
    }

    /// A rigid placement [R | t] and its inverse [R^T | -R^T t], moved: the rotation as it is,
    /// the translation mapped, the inverse's translation from it in f64.
    fn rigid(&self, world_from_object: Mat4, object_from_world: Mat4) -> (Mat4, Mat4) {
        let t = self.point(world_from_object.w_axis.truncate());
        let back = Mat3::from_mat4(object_from_world);
        let u = -(back.as_dmat3() * t.as_dvec3());
        let mut world = world_from_object;
        world.w_axis = t.extend(1.0);
        let mut object = object_from_world;
        object.w_axis = u.as_vec3().extend(1.0);
        (world, object)
    }
}

impl Scene {
    /// The scene, camera and light too, put at `placement` (the same scene at [`Placement::HOME`]).
    pub fn placed(&self, placement: Placement) -> Scene {
        if placement.is_home() {
            return self.clone();
        }
        self.mapped(&placement.map(self))
    }

    /// The same scene, camera and light too, moved so that the centre of its objects is at the
    /// origin: what the robust method traces, so that f32 keeps its digits where the rays are,
    /// however far the scene is from the origin (each coordinate the f64 difference, rounded
    /// once). The centre is the objects', not the camera's, so that a camera that moves leaves the
    /// objects' text, and so the shader, as it is.
    pub fn about_centre(&self) -> Scene {
        let (centre, _) = extent(self);
        if centre == DVec3::ZERO {
            return self.clone();
        }
        self.mapped(&PlacementMap {
            centre: DVec3::ZERO,
            scale: 1.0,
            offset: -centre,
        })
    }

    fn mapped(&self, map: &PlacementMap) -> Scene {
        let s = map.scale as f32;
        let mut scene = self.clone();
        scene.camera.world_from_camera.w_axis = map.point(self.camera.world_from_camera.w_axis.truncate()).extend(1.0);
        scene.light.position = map.point(self.light.position);
        for sphere in &mut scene.spheres {
            sphere.center = map.point(sphere.center);
            sphere.radius *= s;
        }
        for b in &mut scene.boxes {
            if b.world_from_box == Mat4::IDENTITY {
                // An axis-aligned box keeps its identity transforms (which the shader folds away).
                (b.mins, b.maxs) = (map.point(b.mins), map.point(b.maxs));
            } else {
                (b.world_from_box, b.box_from_world) = map.rigid(b.world_from_box, b.box_from_world);
                (b.mins, b.maxs) = (b.mins * s, b.maxs * s);
            }
        }
        for p in &mut scene.planes {
            (p.world_from_plane, p.plane_from_world) = map.rigid(p.world_from_plane, p.plane_from_world);
            (p.width, p.depth) = (p.width * s, p.depth * s);
        }
        if let Some(room) = &mut scene.room {
            (room.mins, room.maxs) = (map.point(room.mins), map.point(room.maxs));
        }
        scene
    }
}

/// How many pixels of `image` differ from `home` by more than [`MOVED_CHANNEL`] in a channel.
pub fn moved_pixels(home: &RgbaImage, image: &RgbaImage) -> usize {
    crate::tolerance::count_differing(home, image, MOVED_CHANNEL)
}

/// "1234 pixels (0.47%) differ from far 0, scale 1 by more than 2/255": what the title, the
/// headless line and the page's status say.
pub fn moved_line(home: &RgbaImage, image: &RgbaImage) -> String {
    let n = moved_pixels(home, image);
    let share = 100.0 * n as f64 / (image.width() * image.height()).max(1) as f64;
    let s = if n == 1 { "" } else { "s" };
    format!(
        "{n} pixel{s} ({share:.2}%) differ{} from far 0, scale 1 by more than {MOVED_CHANNEL}/255",
        if n == 1 { "s" } else { "" }
    )
}

/// "; robust: N pixels moved, lecture: M": under the robust method, what moving changed by
/// each method, each against its own image at home, so that a learner pressing M sees which
/// keeps the image.
pub fn methods_line(robust: usize, lecture: usize) -> String {
    format!("; robust: {robust} pixels moved, lecture: {lecture}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keys_step_by_tens_and_back() {
        let mut p = Placement::HOME;
        for want in [1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e7] {
            p = p.farther();
            assert_eq!(p.far, want);
        }
        for want in [1e6, 1e5, 1e4, 1e3, 100.0, 10.0, 1.0, 0.0, 0.0] {
            p = p.nearer();
            assert_eq!(p.far, want);
        }
        for want in [0.1, 0.01, 1e-3, 1e-4, 1e-4] {
            p = p.scaled(false);
            assert_eq!(p.scale, want);
        }
        for _ in 0..4 {
            p = p.scaled(true);
        }
        assert!(p.is_home(), "{p:?}");
        assert_eq!(Placement { far: 1e5, scale: 0.01 }.describe(), "far 1e5, scale 0.01");
    }

    /// A rotated box, far away and small: the placed scene's box around its objects is the home
    /// one's, scaled about its centre and moved `far` sizes along the direction (worked out
    /// here, not by the map); its corners are where the map puts the home box's, and its two
    /// transforms stay each other's inverse, to f32's precision there.
    #[test]
    fn a_placed_box_is_the_box_moved() {
        let home = crate::scenes::program_16_5();
        let at = Placement { far: 1e3, scale: 0.01 };
        let placed = home.placed(at);
        let ((centre, size), (moved_centre, moved_size)) = (extent(&home), extent(&placed));
        let d = DVec3::from_array(DIRECTION);
        let want = centre + d / d.length() * (1e3 * size);
        // Within the few roundings to f32 of coordinates this far out.
        let f32_steps = 4.0 * f64::from(f32::EPSILON) * want.abs().max_element();
        assert!(
            (moved_centre - want).abs().max_element() < f32_steps,
            "{moved_centre} against {want}"
        );
        assert!(
            (moved_size - 0.01 * size).abs() < f32_steps,
            "{moved_size} against {}",
            0.01 * size
        );
        assert_eq!(placed.boxes.len(), home.boxes.len());
        let map = at.map(&home);
        for (b, p) in home.boxes.iter().zip(&placed.boxes) {
            for corner in [b.mins, b.maxs, Vec3::new(b.mins.x, b.maxs.y, b.mins.z)] {
                let want = map.point(b.world_from_box.transform_point3(corner));
                let got = p.world_from_box.transform_point3(corner * at.scale as f32);
                assert!((want - got).length() < 1e-3, "{want} against {got}");
                let back = p.box_from_world.transform_point3(got);
                assert!((back - corner * at.scale as f32).length() < 1e-3, "{back}");
            }
        }
    }
}
