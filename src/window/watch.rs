//! `--watch` and `--exercise`: the window reads the modules from a folder, and again whenever
//! one changes there.

use std::path::PathBuf;

use winit::event_loop::EventLoopProxy;

use super::wake::Wake;
use crate::error::{Error, Result};
use crate::exercise::Lesson;
use crate::shader::Module;

/// A folder whose modules the window traces as they are saved.
#[derive(Clone, Debug)]
pub struct WatchRequest {
    pub dir: PathBuf,
    /// Only this exercise's module is read from there, from the exercise's file (`--exercise`),
    /// and checked; every module, from `<module>.wgsl`, when None (`--watch`).
    pub only: Option<Lesson>,
}

/// The watch under way: what watches the folder (dropping it stops the watching), what is read
/// from there, and the texts last read.
pub(super) struct ActiveWatch {
    _watcher: notify::RecommendedWatcher,
    pub(super) request: WatchRequest,
    last: Vec<String>,
    /// Whether the tracer traces the texts last read: false until they first compile, when it
    /// traces the built-in modules, which the check must not take for the learner's.
    pub(super) traced: bool,
}

impl ActiveWatch {
    /// Starts watching the request's folder; each change there wakes the loop.
    pub(super) fn start(request: &WatchRequest, proxy: EventLoopProxy<Wake>) -> Result<ActiveWatch> {
        use notify::Watcher as _;
        let dir = &request.dir;
        let cannot = |e: notify::Error| Error::runtime(format!("--watch cannot watch {}: {e}", dir.display()));
        let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            if event.is_ok_and(|e| e.kind.is_modify() || e.kind.is_create()) {
                // An editor's save is a truncate and a write, or a write and a rename: read the
                // files a moment after, not between the steps.
                std::thread::sleep(std::time::Duration::from_millis(50));
                let _ = proxy.send_event(Wake::ShadersChanged);
            }
        })
        .map_err(cannot)?;
        watcher
            .watch(dir, notify::RecursiveMode::NonRecursive)
            .map_err(cannot)?;
        Ok(ActiveWatch {
            _watcher: watcher,
            request: request.clone(),
            last: Vec::new(),
            traced: false,
        })
    }

    /// The texts of `modules` as they are saved now, if they changed since the last read (the
    /// built-in text for every module but the exercise's, under `--exercise`).
    pub(super) fn reload(&mut self, modules: &[Module]) -> std::io::Result<Option<Vec<String>>> {
        let texts = modules
            .iter()
            .map(|m| {
                let path = match self.request.only.map(|l| l.exercise) {
                    Some(exercise) if exercise.module == m.name => exercise.path(),
                    Some(_) => return Ok(m.source.to_string()),
                    None => self.request.dir.join(format!("{}.wgsl", m.name)),
                };
                std::fs::read_to_string(&path)
                    .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
            })
            .collect::<std::io::Result<Vec<String>>>()?;
        if texts == self.last {
            return Ok(None);
        }
        self.last = texts.clone();
        Ok(Some(texts))
    }

    /// Whether a read came before this one.
    pub(super) fn read_before(&self) -> bool {
        !self.last.is_empty()
    }

    /// The texts last read, once they compiled.
    pub(super) fn traced_texts(&self) -> Option<Vec<String>> {
        self.traced.then(|| self.last.clone())
    }
}
