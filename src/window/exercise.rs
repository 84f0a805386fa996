//! `--exercise` in the window: each save of the learner's file that compiles is checked on a
//! thread of its own, in every setup, as `--headless` checks it; the title gives the verdict's
//! line, Y flips between the learner's image of the setup where it failed and the course's, D
//! shows their difference, and H gives the next hint.

use std::sync::{Arc, mpsc};

use super::display;
use super::wake::Wake;
use crate::exercise::judge::{Judge, Outcome, Verdict};
use crate::exercise::{Lesson, guard, runner};
use crate::gpu::Gpu;
use crate::shader::Module;

/// What the window shows in place of its own image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Shown {
    /// Its own trace: the learner's module in the window's view.
    Live,
    /// The course's image of the setup where the check failed.
    Course,
    /// The learner's image of that setup.
    Yours,
    /// Their difference.
    Difference,
}

/// The exercise's check, kept by the window.
pub(super) struct ExerciseCheck {
    pub(super) lesson: Lesson,
    /// Texts for the checking thread.
    texts: mpsc::Sender<String>,
    /// The last verdict, and whether a newer text is being checked.
    verdict: Option<Verdict>,
    checking: bool,
    shown: Shown,
    /// The image shown in place of the window's own, as the display takes it.
    pub(super) texture: Option<wgpu::Texture>,
}

impl ExerciseCheck {
    /// Starts the checking thread, which keeps the course's images between checks.
    pub(super) fn new(gpu: Arc<Gpu>, lesson: Lesson, proxy: winit::event_loop::EventLoopProxy<Wake>) -> ExerciseCheck {
        let (texts, received) = mpsc::channel::<String>();
        std::thread::spawn(move || {
            let mut judge = Judge::new(&gpu);
            while let Ok(first) = received.recv() {
                // Only the newest of the texts saved meanwhile is worth checking.
                let text = received.try_iter().last().unwrap_or(first);
                let verdict = judge.check(&lesson, &text);
                if proxy.send_event(Wake::Checked(verdict)).is_err() {
                    return;
                }
            }
        });
        ExerciseCheck {
            lesson,
            texts,
            verdict: None,
            checking: false,
            shown: Shown::Live,
            texture: None,
        }
    }

    /// Checks `text` (the learner's module), off the loop.
    pub(super) fn check(&mut self, text: String) {
        self.checking = self.texts.send(text).is_ok();
    }

    /// The check's line for the title.
    pub(super) fn line(&self) -> String {
        let name = self.lesson.exercise.name;
        match (&self.verdict, self.checking) {
            (_, true) => format!(
                "{name}: checking your {} in every setup…",
                self.lesson.exercise.functions().join(" and ")
            ),
            (Some(verdict), false) => format!("{name}: {verdict}"),
            (None, false) => format!("{name}: not checked: your file does not compile yet"),
        }
    }

    /// The learner's text does not compile: the last verdict was of another text. The line to
    /// show.
    pub(super) fn not_compiled(&mut self) -> String {
        self.verdict = None;
        self.checking = false;
        self.line()
    }

    /// `texts` with the exercise's module guarded for `limit` turns of each loop, so that a loop
    /// that never ends cannot hang the window.
    pub(super) fn guard(&self, modules: &[Module], texts: &mut [String], limit: u32) {
        for (m, text) in modules.iter().zip(texts) {
            if m.name == self.lesson.exercise.module {
                *text = guard::guarded(text, limit);
            }
        }
    }

    /// A verdict from the thread: kept, said on the terminal, its images written beside the
    /// learner's file. The line to show.
    pub(super) fn checked(&mut self, verdict: crate::Result<Verdict>) -> String {
        self.checking = false;
        let exercise = self.lesson.exercise;
        let verdict = match verdict {
            Ok(verdict) => verdict,
            Err(e) => return format!("{}: not checked: {e}", exercise.name),
        };
        self.shown = Shown::Live;
        self.texture = None;
        println!("{}: {verdict}", exercise.name);
        if let Err(e) = runner::write_images(exercise, &verdict, None) {
            eprintln!("{}: {e}", exercise.name);
        }
        self.verdict = Some(verdict);
        self.line()
    }

    /// H: the exercise's next hint, said on the terminal too.
    pub(super) fn hint(&self) -> String {
        match self.lesson.exercise.next_hint() {
            Ok(hint) => {
                println!("{hint}");
                hint
            }
            Err(e) => e.to_string(),
        }
    }

    /// Y (or D, for the difference): the next image shown in place of the window's own, said on
    /// the terminal; the status line saying which, or why there is none.
    pub(super) fn flip(&mut self, gpu: &Gpu, difference: bool) -> String {
        let (image, line) = self.next_image(difference);
        self.texture = image.map(|image| display::upload(gpu, &image, "the check's image"));
        println!("{}: {line}", self.lesson.exercise.name);
        line
    }

    /// The next image to show (None for the window's own), and the status line saying which.
    fn next_image(&mut self, difference: bool) -> (Option<image::RgbaImage>, String) {
        self.texture = None;
        let Some(Outcome::Differs(w)) = self.verdict.as_ref().map(|v| &v.outcome) else {
            self.shown = Shown::Live;
            return (
                None,
                "Y and D show the setup where the check failed, once it has".to_string(),
            );
        };
        self.shown = match (self.shown, difference) {
            (Shown::Difference, true) => Shown::Live,
            (_, true) => Shown::Difference,
            (Shown::Live | Shown::Difference, false) => Shown::Course,
            (Shown::Course, false) => Shown::Yours,
            (Shown::Yours, false) => Shown::Live,
        };
        let (image, what) = match self.shown {
            Shown::Live => {
                return (
                    None,
                    "your module in the window's view (Y: the course's image of the setup that failed)".to_string(),
                );
            }
            Shown::Course => (&w.course, "the course's image"),
            Shown::Yours => (&w.yours, "your image"),
            Shown::Difference => (&w.difference, "where yours differs (magenta)"),
        };
        (
            Some(image.clone()),
            format!("showing {what} in {} (Y flips, D the difference)", w.setup),
        )
    }
}
