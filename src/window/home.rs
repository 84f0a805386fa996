//! Away from home (F, N, + and -): the same view traced at home by a tracer of its own, to
//! count the pixels that moving the scene changed.

use std::sync::Arc;

use winit::event_loop::EventLoopProxy;

use super::view::View;
use super::wake::{Wake, spawn_compile};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::placement;
use crate::settings::RenderOptions;
use crate::tracer::{Compiled, Tracer};

/// The view at home and its count. Its pipelines compile off the loop, as the window's own do;
/// a new tracer is a new epoch, and a pipeline compiled for an older one is dropped.
pub(super) struct HomeCount {
    tracer: Option<Tracer>,
    compiling: bool,
    epoch: u64,
}

impl HomeCount {
    pub(super) fn new() -> HomeCount {
        HomeCount {
            tracer: None,
            compiling: false,
            epoch: 0,
        }
    }

    /// Drops the home tracer, and any pipeline still compiling for it: made again, from the
    /// window's texts and layers, when it is next needed.
    pub(super) fn forget(&mut self) {
        self.tracer = None;
        self.compiling = false;
        self.epoch += 1;
    }

    /// The line for the image `tracer` traced of `view`: how many of its pixels differ from the
    /// same view traced at home.
    pub(super) fn count(
        &mut self,
        gpu: &Arc<Gpu>,
        proxy: &EventLoopProxy<Wake>,
        tracer: &Tracer,
        view: &View,
        options: &RenderOptions,
    ) -> Result<String> {
        let (at_home, placement) = (view.at_home(), view.placement);
        let home = match &mut self.tracer {
            Some(home) => home,
            None => {
                // The texts the window traces, which compiled (the last read may not have).
                let mut home = Tracer::new(gpu, tracer.modules(), at_home.clone(), &view.layers)?;
                if let Some(texts) = tracer.texts() {
                    home.set_texts(texts.to_vec(), options)?;
                }
                self.tracer.insert(home)
            }
        };
        home.set_scene(at_home)?;
        if !home.is_compiled(options) {
            // Compiled off the loop, as the window's own pipelines are; then traced again.
            if !self.compiling
                && let Some(job) = home.compile_job(options)
            {
                self.compiling = true;
                let epoch = self.epoch;
                spawn_compile(job, gpu, proxy, move |compiled, _| Wake::HomeCompiled(compiled, epoch));
            }
            return Ok(format!(
                "{}: counting what moving changed once the view at home compiles",
                placement.describe()
            ));
        }
        let at_home = home.render(gpu, options)?.image;
        let image = tracer.read_back(gpu)?;
        Ok(format!(
            "{}: {} (R goes back, and to the check)",
            placement.describe(),
            placement::moved_line(&at_home, &image)
        ))
    }

    /// The home tracer's pipeline arrived: true when it is this epoch's, and the next frame
    /// counts; an error is said, and tried again only when the view next changes.
    pub(super) fn compiled(&mut self, compiled: Result<Compiled>, epoch: u64) -> Result<bool> {
        if epoch != self.epoch {
            return Ok(false);
        }
        self.compiling = false;
        let compiled = compiled?;
        Ok(match &mut self.tracer {
            Some(tracer) => {
                tracer.add_compiled(compiled);
                true
            }
            None => false,
        })
    }

    /// L: the home tracer's sky box too.
    pub(super) fn set_layers(&mut self, gpu: &Gpu, layers: &[image::RgbaImage]) -> Result<()> {
        match &mut self.tracer {
            Some(home) => home.set_layers(gpu, layers),
            None => Ok(()),
        }
    }
}
