//! What wakes the event loop from another thread, and the one way a pipeline is compiled there.

use std::sync::Arc;
use std::time::Instant;

use winit::event_loop::EventLoopProxy;

use crate::error::{Error, Result};
use crate::exercise::judge::Verdict;
use crate::gpu::Gpu;
use crate::tracer::{CompileJob, Compiled};

/// What wakes the event loop from elsewhere.
pub(super) enum Wake {
    /// A pipeline compiled on another thread, and how long that took (or why it failed).
    Compiled(Result<Compiled>, f64),
    /// A file in the watched folder changed (`--watch`, `--exercise`).
    ShadersChanged,
    /// A pipeline for the count away from home, for one of its tracers; the number is the
    /// count's epoch, since a later one has other texts or layers.
    HomeCompiled(Result<Compiled>, u64, Part),
    /// The exercise's check of the learner's last text.
    Checked(Result<Verdict>),
}

/// Which of the count's tracers a pipeline was compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Part {
    /// The view at home.
    Home,
    /// The lecture's method where the window's scene is, beside the robust method.
    LectureHere,
}

/// Compiles `job` on another thread, then wakes the loop with `wake(compiled, ms)`.
pub(super) fn spawn_compile(
    job: CompileJob,
    gpu: &Arc<Gpu>,
    proxy: &EventLoopProxy<Wake>,
    wake: impl FnOnce(Result<Compiled>, f64) -> Wake + Send + 'static,
) {
    let (gpu, proxy) = (Arc::clone(gpu), proxy.clone());
    std::thread::spawn(move || {
        let start = Instant::now();
        // A panic must still end the compile, or the window would wait for it for good.
        let compiled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job.run(&gpu)))
            .unwrap_or_else(|_| Err(Error::runtime("compiling the shader panicked")));
        let _ = proxy.send_event(wake(compiled, start.elapsed().as_secs_f64() * 1e3));
    });
}
