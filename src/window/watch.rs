//! `--watch` and `--exercise`: the window reads the modules from a folder, traces them, and
//! again whenever one changes there; a mistake is said in one line and the last image stays.

use super::exercise::ExerciseCheck;
use super::state::State;
use super::{Wake, Watched};
use crate::error::{Error, Result};
use crate::stage::Stage;

/// `--watch` or `--exercise`: what watches the folder (dropping it stops the watching), what is
/// read from there, and the texts last read.
pub(super) struct Watching {
    _watcher: notify::RecommendedWatcher,
    pub(super) watched: Watched,
    pub(super) last: Vec<String>,
    /// Whether the tracer traces the texts last read: false until they first compile, when it
    /// traces the built-in modules, which the check must not take for the learner's.
    pub(super) traced: bool,
}

impl State {
    /// `--watch` or `--exercise`: starts watching the folder, and traces the modules as they are
    /// there now.
    pub(super) fn watch(&mut self, stage: &Stage, watched: &Watched) -> Result<()> {
        let dir = watched.dir.clone();
        use notify::Watcher as _;
        let proxy = self.proxy.clone();
        let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            if event.is_ok_and(|e| e.kind.is_modify() || e.kind.is_create()) {
                // An editor's save is a truncate and a write, or a write and a rename: read the
                // files a moment after, not between the steps.
                std::thread::sleep(std::time::Duration::from_millis(50));
                let _ = proxy.send_event(Wake::ShadersChanged);
            }
        })
        .map_err(|e| Error::runtime(format!("--watch cannot watch {}: {e}", dir.display())))?;
        watcher
            .watch(&dir, notify::RecursiveMode::NonRecursive)
            .map_err(|e| Error::runtime(format!("--watch cannot watch {}: {e}", dir.display())))?;
        self.watch = Some(Watching {
            _watcher: watcher,
            watched: watched.clone(),
            last: Vec::new(),
            traced: false,
        });
        println!("{}: watching {} for changes", stage.name, dir.display());
        if let Some(lesson) = watched.only {
            self.exercise = Some(ExerciseCheck::new(self.gpu.clone(), lesson, self.proxy.clone()));
        }
        self.reload(stage);
        Ok(())
    }

    /// Reads the watched modules from their folder and, where they changed and compile, traces
    /// them. A mistake is said in one line, on the terminal and in the title, and the last
    /// image stays.
    pub(super) fn reload(&mut self, stage: &Stage) {
        let Some(Watching { watched, last, .. }) = &self.watch else {
            return;
        };
        let texts: std::io::Result<Vec<String>> = self
            .tracer
            .modules()
            .iter()
            .map(|m| {
                let path = match watched.only.map(|l| l.exercise) {
                    Some(exercise) if exercise.module == m.name => exercise.path(),
                    Some(_) => return Ok(m.source.to_string()),
                    None => watched.dir.join(format!("{}.wgsl", m.name)),
                };
                std::fs::read_to_string(&path)
                    .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
            })
            .collect();
        let texts = match texts {
            Ok(texts) if &texts == last => return,
            Ok(texts) => texts,
            Err(e) => {
                self.status = Some(format!("cannot read the shaders: {e}"));
                eprintln!("{}: --watch: cannot read the shaders: {e}", stage.name);
                self.show_title();
                return;
            }
        };
        let first = last.is_empty();
        let module = watched.only.map(|l| l.exercise.module);
        if let Some(watching) = &mut self.watch {
            watching.last = texts.clone();
        }
        let learners = module.and_then(|name| {
            let i = self.tracer.modules().iter().position(|m| m.name == name)?;
            Some(texts[i].clone())
        });
        match self.trace_texts(texts) {
            Ok(()) => {
                if let (Some(exercise), Some(text)) = (&mut self.exercise, learners) {
                    exercise.check(text);
                }
                // Made again, from these texts, when it is next needed.
                self.forget_home();
                if !first {
                    println!("{}: the shaders changed; tracing them", stage.name);
                }
                if let Some(watching) = &mut self.watch {
                    watching.traced = true;
                }
                self.status = None;
                self.dirty = true;
                self.window.request_redraw();
            }
            Err(e) => {
                eprintln!("{}: {e}", stage.name);
                self.status = Some(e.to_string());
                // The last verdict was of another text.
                if let Some(exercise) = &mut self.exercise {
                    exercise.verdict = None;
                    exercise.checking = false;
                    let line = exercise.line();
                    self.set_check_line(line);
                }
                self.show_title();
            }
        }
    }

    /// Traces `texts`, the exercise's module among them with the check's loop guard, for the
    /// window's scene and depth, so that a loop that never ends cannot hang the window.
    fn trace_texts(&mut self, mut texts: Vec<String>) -> Result<()> {
        if let Some(exercise) = &self.exercise {
            let module = exercise.lesson.exercise.module;
            let limit = crate::exercise::guard::limit(self.home.branching(), self.options.max_depth);
            for (m, text) in self.tracer.modules().iter().zip(&mut texts) {
                if m.name == module {
                    *text = crate::exercise::guard::guarded(text, limit);
                }
            }
        }
        self.tracer.set_texts(texts, &self.options)
    }

    /// Under `--exercise`, after a change of depth: the learner's text guarded for the new one.
    pub(super) fn reguard(&mut self) {
        let Some(texts) = self.watch.as_ref().filter(|w| w.traced).map(|w| w.last.clone()) else {
            return;
        };
        if self.exercise.is_some()
            && let Err(e) = self.trace_texts(texts)
        {
            self.status = Some(e.to_string());
        }
    }

    /// The title ends with the check's line: `line` in its place, and a frame, so that the frame
    /// log says it too.
    fn set_check_line(&mut self, line: String) {
        let old = std::mem::replace(&mut self.check_line, line);
        if let Some(start) = self.title.strip_suffix(&old) {
            self.title = format!("{start}{}", self.check_line);
        }
        self.window.request_redraw();
    }
}

impl State {
    /// The exercise's verdict on the learner's last text: the title's line.
    pub(super) fn exercise_checked(&mut self, verdict: crate::Result<crate::exercise::judge::Verdict>) {
        let Some(exercise) = &mut self.exercise else {
            return;
        };
        let line = match verdict {
            Ok(verdict) => exercise.checked(verdict),
            Err(e) => {
                exercise.checking = false;
                format!("{}: not checked: {e}", exercise.lesson.exercise.name)
            }
        };
        self.set_check_line(line);
        self.show_title();
    }

    /// Y, or D under `--exercise`: the next of the failing setup's images, or the live view.
    pub(super) fn flip_exercise(&mut self, difference: bool) {
        let Some(exercise) = &mut self.exercise else {
            self.status = Some("Y flips between your image and the course's with --exercise".to_string());
            self.show_title();
            return;
        };
        let (image, line) = exercise.flip(difference);
        exercise.texture = image.map(|image| super::state::upload(&self.gpu, &image, "the check's image"));
        println!("{}: {line}", exercise.lesson.exercise.name);
        self.status = Some(line);
        self.show_title();
        self.window.request_redraw();
    }

    /// H: the exercise's next hint, on the terminal and in the title.
    pub(super) fn hint(&mut self) {
        self.status = Some(match &self.exercise {
            Some(exercise) => match exercise.lesson.exercise.next_hint() {
                Ok(hint) => {
                    println!("{hint}");
                    hint
                }
                Err(e) => e.to_string(),
            },
            None => "H gives the exercise's hints with --exercise".to_string(),
        });
        self.show_title();
    }
}
