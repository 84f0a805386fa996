//! What the window looks at: the scene at home with its light where the arrow keys put it, where
//! F, N, + and - place it, the sky box's faces, and the camera the mouse orbits.

use crate::controls::Orbit;
use crate::placement::Placement;
use crate::scene::Scene;
use crate::sky::Sky;

pub(super) struct View {
    /// The scene as the stage made it, with the light as the arrow keys moved it: the scene at
    /// home, which `placement` puts elsewhere.
    pub(super) home: Scene,
    /// The scene's images, loaded.
    pub(super) layers: Vec<image::RgbaImage>,
    pub(super) placement: Placement,
    /// L: the sky box's faces.
    pub(super) sky: Sky,
    pub(super) orbit: Orbit,
    /// The stage's own camera, as an orbit.
    pub(super) home_orbit: Orbit,
    /// Where a drag with the left button was last seen, while it lasts.
    pub(super) drag_from: Option<(f64, f64)>,
    pub(super) cursor: (f64, f64),
}

impl View {
    pub(super) fn new(home: Scene, layers: Vec<image::RgbaImage>, placement: Placement, sky: Sky) -> View {
        let orbit = Orbit::for_scene(&home);
        View {
            home,
            layers,
            placement,
            sky,
            orbit,
            home_orbit: orbit,
            drag_from: None,
            cursor: (0.0, 0.0),
        }
    }

    /// The scene as it is seen now, at home.
    pub(super) fn at_home(&self) -> Scene {
        let mut scene = self.home.clone();
        // At home the stage's own camera, bit for bit, which the lecture's image was made with.
        if self.orbit != self.home_orbit {
            scene.camera.world_from_camera = self.orbit.world_from_camera();
        }
        scene
    }

    /// The scene as it is seen now, where it is placed.
    pub(super) fn placed(&self) -> Scene {
        self.at_home().placed(self.placement)
    }

    /// The cursor moved to `(x, y)`: true if a drag turned the camera.
    pub(super) fn cursor_moved(&mut self, x: f64, y: f64) -> bool {
        self.cursor = (x, y);
        let Some((from_x, from_y)) = self.drag_from else {
            return false;
        };
        self.drag_from = Some(self.cursor);
        self.orbit.drag(x - from_x, y - from_y);
        true
    }

    /// The left button pressed (a drag starts at the cursor) or released.
    pub(super) fn press(&mut self, pressed: bool) {
        self.drag_from = pressed.then_some(self.cursor);
    }
}
