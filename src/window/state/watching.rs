//! `--watch` and `--exercise` in the window: the watched texts traced as they are saved, and
//! the exercise's check of the learner's module, its images (Y, D) and its hints (H).

use super::State;
use crate::error::Result;
use crate::exercise::judge::Verdict;
use crate::stage::Stage;
use crate::window::exercise::ExerciseCheck;
use crate::window::watch::{ActiveWatch, WatchRequest};

impl State {
    /// `--watch` or `--exercise`: starts watching the folder, and traces the modules as they are
    /// there now.
    pub(in crate::window) fn watch(&mut self, stage: &Stage, request: &WatchRequest) -> Result<()> {
        self.watch = Some(ActiveWatch::start(request, self.proxy.clone())?);
        println!("{}: watching {} for changes", stage.name, request.dir.display());
        if let Some(lesson) = request.only {
            self.exercise = Some(ExerciseCheck::new(self.gpu.clone(), lesson, self.proxy.clone()));
        }
        self.reload(stage);
        Ok(())
    }

    /// Reads the watched modules and, where they changed and compile, traces them (and checks
    /// the exercise's). A mistake is said in one line, on the terminal and in the title, and the
    /// last image stays.
    pub(in crate::window) fn reload(&mut self, stage: &Stage) {
        let Some(watch) = &mut self.watch else {
            return;
        };
        let first = !watch.read_before();
        let texts = match watch.reload(self.tracer.modules()) {
            Ok(Some(texts)) => texts,
            Ok(None) => return,
            Err(e) => {
                eprintln!("{}: --watch: cannot read the shaders: {e}", stage.name);
                return self.say(format!("cannot read the shaders: {e}"));
            }
        };
        let learners = self.exercise.as_ref().and_then(|exercise| {
            let module = exercise.lesson.exercise.module;
            let i = self.tracer.modules().iter().position(|m| m.name == module)?;
            Some(texts[i].clone())
        });
        match self.trace_texts(texts) {
            Ok(()) => {
                if let (Some(exercise), Some(text)) = (&mut self.exercise, learners) {
                    exercise.check(text);
                }
                // Made again, from these texts, when it is next needed.
                self.home.forget();
                if !first {
                    println!("{}: the shaders changed; tracing them", stage.name);
                }
                if let Some(watch) = &mut self.watch {
                    watch.traced = true;
                }
                self.title.status = None;
                self.dirty = true;
                self.screen.window.request_redraw();
            }
            Err(e) => {
                eprintln!("{}: {e}", stage.name);
                self.title.status = Some(e.to_string());
                if let Some(line) = self.exercise.as_mut().map(ExerciseCheck::not_compiled) {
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
            let limit = crate::exercise::guard::limit(self.view.home.branching(), self.options.max_depth);
            exercise.guard(self.tracer.modules(), &mut texts, limit);
        }
        self.tracer.set_texts(texts, &self.options)
    }

    /// Under `--exercise`, after a change of depth: the learner's text guarded for the new one.
    pub(in crate::window) fn reguard(&mut self) {
        let Some(texts) = self.watch.as_ref().and_then(ActiveWatch::traced_texts) else {
            return;
        };
        if self.exercise.is_some()
            && let Err(e) = self.trace_texts(texts)
        {
            self.title.status = Some(e.to_string());
        }
    }

    /// The title ends with the check's line: `line` in its place, and a frame, so that the frame
    /// log says it too.
    fn set_check_line(&mut self, line: String) {
        let old = std::mem::replace(&mut self.checker.line, line);
        self.title.replace_check_line(&old, &self.checker.line);
        self.screen.window.request_redraw();
    }

    /// The exercise's verdict on the learner's last text: the title's line.
    pub(in crate::window) fn exercise_checked(&mut self, verdict: Result<Verdict>) {
        let Some(exercise) = &mut self.exercise else {
            return;
        };
        let line = exercise.checked(verdict);
        self.set_check_line(line);
        self.show_title();
    }

    /// Y, or D under `--exercise`: the next of the failing setup's images, or the live view.
    pub(in crate::window) fn flip_exercise(&mut self, difference: bool) {
        let status = match &mut self.exercise {
            Some(exercise) => exercise.flip(&self.gpu, difference),
            None => "Y flips between your image and the course's with --exercise".to_string(),
        };
        self.say(status);
        self.screen.window.request_redraw();
    }

    /// H: the exercise's next hint, on the terminal and in the title.
    pub(in crate::window) fn hint(&mut self) {
        let status = match &self.exercise {
            Some(exercise) => exercise.hint(),
            None => "H gives the exercise's hints with --exercise".to_string(),
        };
        self.say(status);
    }
}
