//! What the window is asked to show and do.

use std::path::PathBuf;

use super::watch::WatchRequest;
use crate::placement::Placement;
use crate::settings::RenderOptions;
use crate::sky::Sky;

/// What the window is asked to show and do (the command line's `Args::window` fills it in).
#[derive(Clone, Debug)]
pub struct WindowOptions {
    pub scene: String,
    /// An image in place of the scene's first texture.
    pub texture: Option<PathBuf>,
    /// The first frame's size, method, samples, depth and threshold.
    pub render: RenderOptions,
    /// Where the scene starts: `--far` and `--scale`.
    pub placement: Placement,
    /// The sky box's faces: `--sky`.
    pub sky: Sky,
    /// `--converge`: the most samples per pixel to average while nothing changes.
    pub converge: u32,
    /// `--watch` or `--exercise`: the modules to read from a folder and trace again when one changes.
    pub watch: Option<WatchRequest>,
    /// Where S saves, numbered; the stage's default name when None.
    pub output: Option<PathBuf>,
    /// Test hook: close the window after this many frames.
    pub frames: Option<u64>,
    /// Test hook: save the last frame the window showed.
    pub screenshot: Option<PathBuf>,
    /// Test hook: resize the window to these sizes, one per frame, before the last frames.
    pub resize: Vec<(u32, u32)>,
}
