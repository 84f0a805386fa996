//! What the keys and the mouse do, in the window and on the page: the bindings, in the one
//! table that `--help` prints too, each key's action, and the orbit the mouse drives. No window
//! system here: the window turns its keys into the names used below ([`action`]).

use glam::{Mat4, Vec3};

use crate::placement::Placement;
use crate::scene::Scene;
use crate::scenes;
use crate::stage::Stage;

/// One line of the key table.
pub struct Binding {
    pub keys: &'static str,
    pub does: &'static str,
    /// Only for stages with a ray stack.
    pub stack_only: bool,
    /// Only for stages with a sky box's faces.
    pub sky_only: bool,
}

const fn binding(keys: &'static str, does: &'static str) -> Binding {
    Binding {
        keys,
        does,
        stack_only: false,
        sky_only: false,
    }
}

/// The key table's lines that `stage` has.
pub fn keys_of(stage: &Stage) -> impl Iterator<Item = &'static Binding> {
    let (stack, sky) = (stage.features().stack, stage.has_sky());
    KEYS.iter()
        .filter(move |k| (stack || !k.stack_only) && (sky || !k.sky_only))
}

/// The window's keys and mouse, as `--help` lists them.
pub const KEYS: &[Binding] = &[
    binding("Esc", "quit"),
    binding("S", "save the image as a PNG"),
    binding("drag", "orbit the camera"),
    binding("scroll", "zoom"),
    binding(
        "R",
        "back to the lecture's view: its camera, light, method, samples, depth, place and sky",
    ),
    binding(
        "D",
        "show the pixels that differ from the lecture's image (at the lecture's view; with --exercise, from the course's in the setup that failed)",
    ),
    binding(
        "Y",
        "with --exercise: the course's image of the setup where the check failed, then yours, then the live view",
    ),
    binding("H", "with --exercise: the next hint"),
    binding("arrow keys", "move the light"),
    binding("M", "switch between the lecture's and the robust methods"),
    binding(
        "F / N",
        "the whole scene ten times farther / nearer, off the axes (the title counts the pixels that change)",
    ),
    binding("+ / -", "the whole scene ten times bigger / smaller, about its centre"),
    Binding {
        keys: "L",
        does: "the sky box's labelled faces, which show which way each runs, or the sky over the sea",
        stack_only: false,
        sky_only: true,
    },
    Binding {
        keys: "[ / ]",
        does: "one level shallower / deeper",
        stack_only: true,
        sky_only: false,
    },
];

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    Quit,
    Save,
    /// Back to the lecture's view, which the check compares.
    ResetView,
    /// Show or hide the difference from the lecture's image.
    ToggleDifference,
    ToggleMethod,
    /// F, N, + and -: the scene put elsewhere.
    Place(Step),
    /// L: the other sky box faces.
    ToggleSky,
    MoveLight(Vec3),
    /// Change the depth by this many levels.
    Depth(i32),
    /// Y: the course's image or the learner's of the setup where the exercise's check failed.
    FlipExercise,
    /// H: the exercise's next hint.
    Hint,
}

/// A step of F, N, + or -.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    Farther,
    Nearer,
    Bigger,
    Smaller,
}

impl Step {
    pub fn apply(self, placement: Placement) -> Placement {
        match self {
            Step::Farther => placement.farther(),
            Step::Nearer => placement.nearer(),
            Step::Bigger => placement.scaled(true),
            Step::Smaller => placement.scaled(false),
        }
    }
}

/// How far one arrow key press moves the light, in world units.
pub const LIGHT_STEP: f32 = 0.5;

/// How far a mouse drag of one pixel turns the camera.
pub const RADIANS_PER_PIXEL: f64 = 0.01;

/// The pitch stops this short of the poles.
pub const PITCH_LIMIT: f32 = 1.5;

/// How much closer one line of scrolling takes the camera.
pub const ZOOM_PER_LINE: f32 = 0.9;

/// Pixels of a touchpad's scroll that make one line.
pub const PIXELS_PER_LINE: f64 = 40.0;

/// The action of the key named `key` in [`KEYS`], if it has one (the depth keys only with a
/// stack, L only with a sky): a character ("s", "[") or a named key as the browser calls it
/// ("Escape", "ArrowLeft").
pub fn action(key: &str, has_stack: bool, has_sky: bool) -> Option<Action> {
    Some(match key {
        "Escape" => Action::Quit,
        "s" | "S" => Action::Save,
        "r" | "R" => Action::ResetView,
        "d" | "D" => Action::ToggleDifference,
        "m" | "M" => Action::ToggleMethod,
        "y" | "Y" => Action::FlipExercise,
        "h" | "H" => Action::Hint,
        "f" | "F" => Action::Place(Step::Farther),
        "n" | "N" => Action::Place(Step::Nearer),
        "+" | "=" => Action::Place(Step::Bigger),
        "-" | "_" => Action::Place(Step::Smaller),
        "ArrowLeft" => Action::MoveLight(Vec3::NEG_X * LIGHT_STEP),
        "ArrowRight" => Action::MoveLight(Vec3::X * LIGHT_STEP),
        "ArrowUp" => Action::MoveLight(Vec3::Y * LIGHT_STEP),
        "ArrowDown" => Action::MoveLight(Vec3::NEG_Y * LIGHT_STEP),
        "l" | "L" if has_sky => Action::ToggleSky,
        "[" if has_stack => Action::Depth(-1),
        "]" if has_stack => Action::Depth(1),
        _ => return None,
    })
}

/// An orbit around the origin: the lecture's camera is yaw 0, pitch 0 at its distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
    /// The farthest the camera may zoom out: inside the room, where the scene has one.
    pub far: f32,
}

impl Orbit {
    /// The closest the camera may zoom in.
    pub const NEAR: f32 = 0.5;

    /// The lecture's camera at `distance` from the origin, zooming out to at most `far`.
    pub fn new(distance: f32, far: f32) -> Orbit {
        Orbit {
            yaw: 0.0,
            pitch: 0.0,
            distance,
            far,
        }
    }

    /// The orbit the window starts `scene` with: the camera's distance from the origin, zooming
    /// out no further than a unit inside the room (the lecture's room where there is none).
    pub fn for_scene(scene: &Scene) -> Orbit {
        let distance = scene.camera.world_from_camera.w_axis.truncate().length();
        let half = scene.room.map_or(scenes::ROOM_HALF, |r| 0.5 * (r.maxs.x - r.mins.x));
        Orbit::new(distance, half - 1.0)
    }

    pub fn world_from_camera(&self) -> Mat4 {
        Mat4::from_rotation_y(self.yaw)
            * Mat4::from_rotation_x(self.pitch)
            * Mat4::from_translation(Vec3::Z * self.distance)
    }

    /// A mouse drag of `dx`, `dy` pixels; the pitch stops short of the poles.
    pub fn drag(&mut self, dx: f64, dy: f64) {
        self.yaw -= (dx * RADIANS_PER_PIXEL) as f32;
        self.pitch = (self.pitch - (dy * RADIANS_PER_PIXEL) as f32).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Scrolling by `lines`: each line in takes the camera 10% closer.
    pub fn zoom(&mut self, lines: f32) {
        self.distance = (self.distance * ZOOM_PER_LINE.powf(lines)).clamp(Self::NEAR, self.far);
    }
}
