//! What `versus`'s timing child needs of the library that has changed between revisions. This is
//! the API of today's; `versus.rs` writes the older one's (`OLD_COMPAT`) into a revision that
//! predates it.

use raystages::{RenderOptions, Tracer};

/// The options for a timed render: rays are not counted, as in every speed benchmark.
pub fn timed(tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    tracer.count_rays(false);
    options
}

/// The options for the render whose image is compared: rays counted, as the binaries do.
pub fn counted(tracer: &mut Tracer, options: RenderOptions) -> RenderOptions {
    tracer.count_rays(true);
    options
}
