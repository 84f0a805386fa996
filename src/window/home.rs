//! Away from home (F, N, + and -): the same view traced at home by a tracer of its own, to
//! count the pixels that moving the scene changed. Under the robust method the lecture's is
//! counted too, at the same place, so that M shows which method keeps the image better.

use std::sync::Arc;

use winit::event_loop::EventLoopProxy;

use super::view::View;
use super::wake::{Part, Wake, spawn_compile};
use crate::error::Result;
use crate::gpu::Gpu;
use crate::placement;
use crate::settings::{Method, RenderOptions};
use crate::tracer::{Compiled, Tracer};

/// The view at home and its count. Its pipelines compile off the loop, as the window's own do;
/// a new tracer is a new epoch, and a pipeline compiled for an older one is dropped.
pub(super) struct HomeCount {
    home: Option<Tracer>,
    lecture_here: Option<Tracer>,
    compiling: bool,
    epoch: u64,
}

impl HomeCount {
    pub(super) fn new() -> HomeCount {
        HomeCount {
            home: None,
            lecture_here: None,
            compiling: false,
            epoch: 0,
        }
    }

    /// Drops the count's tracers, and any pipeline still compiling for them: made again, from
    /// the window's texts and layers, when they are next needed.
    pub(super) fn forget(&mut self) {
        self.home = None;
        self.lecture_here = None;
        self.compiling = false;
        self.epoch += 1;
    }

    /// The line for the image `tracer` traced of `view`: how many of its pixels differ from the
    /// same view traced at home, and under the robust method how many the lecture's moved.
    pub(super) fn count(
        &mut self,
        gpu: &Arc<Gpu>,
        proxy: &EventLoopProxy<Wake>,
        tracer: &Tracer,
        view: &View,
        options: &RenderOptions,
    ) -> Result<String> {
        let placement = view.placement;
        let lecture = RenderOptions {
            method: Method::Lecture,
            ..*options
        };
        let robust = options.method == Method::Robust;
        let mut needed = vec![(Part::Home, *options)];
        if robust {
            needed.extend([(Part::Home, lecture), (Part::LectureHere, lecture)]);
        }
        let parts: &[Part] = if robust {
            &[Part::Home, Part::LectureHere]
        } else {
            &[Part::Home]
        };
        for part in parts {
            let scene = match part {
                Part::Home => view.at_home(),
                Part::LectureHere => tracer.scene().clone(),
            };
            let slot = self.slot(*part);
            let counting = match slot {
                Some(counting) => counting,
                None => slot.insert(Tracer::new(gpu, tracer.modules(), scene.clone(), &view.layers)?),
            };
            counting.set_scene(scene)?;
            // The texts the window traces, which compiled (the last read may not have).
            if let Some(texts) = tracer.texts()
                && counting.texts() != Some(texts)
            {
                counting.set_texts(texts.to_vec(), options)?;
            }
        }
        let uncompiled = needed
            .iter()
            .find(|(part, options)| !self.slot(*part).as_ref().is_some_and(|t| t.is_compiled(options)));
        if let Some(&(part, options)) = uncompiled {
            // Compiled off the loop, as the window's own pipelines are; then traced again.
            if !self.compiling
                && let Some(job) = self.slot(part).as_ref().and_then(|t| t.compile_job(&options))
            {
                self.compiling = true;
                let epoch = self.epoch;
                spawn_compile(job, gpu, proxy, move |compiled, _| {
                    Wake::HomeCompiled(compiled, epoch, part)
                });
            }
            return Ok(format!(
                "{}: counting what moving changed once the view at home compiles",
                placement.describe()
            ));
        }
        let mut render = |part, options| match self.slot(part) {
            Some(counting) => counting.render(gpu, options).map(|r| r.image),
            None => unreachable!("every part counted was made above"),
        };
        let at_home = render(Part::Home, options)?;
        let image = tracer.read_back(gpu)?;
        let mut line = format!("{}: {}", placement.describe(), placement::moved_line(&at_home, &image));
        if robust {
            let (lecture_home, lecture_here) = (render(Part::Home, &lecture)?, render(Part::LectureHere, &lecture)?);
            line += &placement::methods_line(
                placement::moved_pixels(&at_home, &image),
                placement::moved_pixels(&lecture_home, &lecture_here),
            );
        }
        Ok(line + " (R goes back, and to the check)")
    }

    fn slot(&mut self, part: Part) -> &mut Option<Tracer> {
        match part {
            Part::Home => &mut self.home,
            Part::LectureHere => &mut self.lecture_here,
        }
    }

    /// A count's pipeline arrived: true when it is this epoch's, and the next frame counts; an
    /// error is said, and tried again only when the view next changes.
    pub(super) fn compiled(&mut self, compiled: Result<Compiled>, epoch: u64, part: Part) -> Result<bool> {
        if epoch != self.epoch {
            return Ok(false);
        }
        self.compiling = false;
        let compiled = compiled?;
        Ok(match self.slot(part) {
            Some(tracer) => {
                tracer.add_compiled(compiled);
                true
            }
            None => false,
        })
    }

    /// L: the count's sky box too.
    pub(super) fn set_layers(&mut self, gpu: &Gpu, layers: &[image::RgbaImage]) -> Result<()> {
        for tracer in [&mut self.home, &mut self.lecture_here].into_iter().flatten() {
            tracer.set_layers(gpu, layers)?;
        }
        Ok(())
    }
}
