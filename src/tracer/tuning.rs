//! How the tracer runs its renders on the GPU, apart from what is rendered.

use std::borrow::Cow;

use crate::generated::ROWS_PER_INVOCATION;
use crate::scene::Scene;
use crate::settings::Method;

/// How the tracer runs its renders on the GPU, apart from what is rendered ([`RenderOptions`]):
/// given when the tracer is made ([`Tracer::with_tuning`]). The benchmarks and a few tests
/// change it; nothing else does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Tuning {
    /// Invocations per workgroup, x by y: 64 x 4 unless a benchmark says otherwise.
    pub workgroup: [u32; 2],
    /// Pixels each invocation traces, one under the other (`ROWS_PER_INVOCATION`): 1 to
    /// [`crate::generated::MAX_ROWS_PER_INVOCATION`], 4 unless a benchmark says otherwise; 1 is the lecture's one
    /// invocation per pixel.
    pub rows_per_invocation: u32,
    /// Clear to pink before every render, even where the shader is known to store every pixel
    /// ([`Tracer::clears_to_pink`]): for the tests that look for pink, and for benchmarks that time a
    /// changed `main.wgsl`, which always clears, against the shipped one.
    pub always_clear: bool,
    /// Make even the framework's own shader with wgpu's loop counters, as an edited text gets
    /// ([`Composed::loops_end`]): for benchmarks that time modules of their own against the
    /// program's, and tests.
    pub loop_counters: bool,
    /// The robust method traces the scene about its centre ([`crate::Scene::about_centre`]); off, it
    /// traces it where it is, for the robust offset's exercise, whose far setup shows its step
    /// only there.
    pub about_centre: bool,
}

impl Tuning {
    /// The scene as `method` traces it: the robust method's moved so that its objects' centre is
    /// at the origin, unless [`Tuning::about_centre`] is off.
    pub fn scene_for<'a>(&self, scene: &'a Scene, method: Method) -> Cow<'a, Scene> {
        match method {
            Method::Robust if self.about_centre => Cow::Owned(scene.about_centre()),
            _ => Cow::Borrowed(scene),
        }
    }

    /// The pixels one workgroup covers, x by y: its invocations, and their rows.
    pub fn tile(&self) -> [u32; 2] {
        let [x, y] = self.workgroup;
        [x, y * self.rows_per_invocation]
    }
}

impl Default for Tuning {
    fn default() -> Self {
        Tuning {
            // Rows of 64: the best shape of at most 256 invocations measured on lavapipe
            // (docs/speed.md); 256 is also what WebGPU allows everywhere.
            workgroup: [64, 4],
            // Four pixels share an invocation's fixed cost (docs/speed.md, rule 8); more would
            // lengthen the driver's compile, which grows with the code written out.
            rows_per_invocation: ROWS_PER_INVOCATION,
            always_clear: false,
            loop_counters: false,
            about_centre: true,
        }
    }
}
