//! The sky box's faces: the sea's, and the labelled ones that show which way each face runs
//! (`--sky`, L in the window).

use crate::scene::Scene;

/// The six sky-box images, in the layer order of the room's faces: face 0 (the -x wall) shows
/// the -x image, 1 the +x, 2 (floor) the -y, 3 (ceiling) the +y, 4 (in front) the -z, 5 the +z.
/// A sky over the sea, each texel the colour of its direction, so that no seam shows where the
/// face coordinates are right.
pub const SKY_FACES: [&str; 6] = [
    "sky_neg_x.png",
    "sky_pos_x.png",
    "sky_neg_y.png",
    "sky_pos_y.png",
    "sky_neg_z.png",
    "sky_pos_z.png",
];

/// Which faces the sky box shows: `--sky`, L in the window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Sky {
    /// A sky over the sea ([`SKY_FACES`]).
    #[default]
    Sea,
    /// The labelled faces ([`LABELLED_FACES`]).
    Labelled,
}

impl Sky {
    pub const ALL: [Sky; 2] = [Sky::Sea, Sky::Labelled];

    /// The `--sky` value.
    pub fn name(self) -> &'static str {
        match self {
            Sky::Sea => "sea",
            Sky::Labelled => "labelled",
        }
    }

    /// The other one (L).
    pub fn toggled(self) -> Sky {
        match self {
            Sky::Sea => Sky::Labelled,
            Sky::Labelled => Sky::Sea,
        }
    }

    fn faces(self) -> [&'static str; 6] {
        match self {
            Sky::Sea => SKY_FACES,
            Sky::Labelled => LABELLED_FACES,
        }
    }
}

impl Scene {
    /// Whether the scene shows the sky box's faces (a room of one colour does not).
    pub fn has_sky(&self) -> bool {
        self.textures
            .iter()
            .any(|t| SKY_FACES.contains(t) || LABELLED_FACES.contains(t))
    }

    /// The scene with its sky box showing `sky`'s faces.
    pub fn with_sky(mut self, sky: Sky) -> Scene {
        for t in &mut self.textures {
            if let Some(face) = SKY_FACES.iter().chain(&LABELLED_FACES).position(|f| f == t) {
                *t = sky.faces()[face % 6];
            }
        }
        self
    }
}

/// The same faces labelled, each its own colour with a border and a corner marker, which show
/// which way each runs (`--sky labelled`, L in the window).
pub const LABELLED_FACES: [&str; 6] = [
    "labelled_neg_x.png",
    "labelled_pos_x.png",
    "labelled_neg_y.png",
    "labelled_pos_y.png",
    "labelled_neg_z.png",
    "labelled_pos_z.png",
];
