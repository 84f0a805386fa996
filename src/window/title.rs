//! The window's title: what the last trace measured and the check's line, how many samples the
//! image holds, and what was last said (a save, a mistake in the watched texts, a hint).

use winit::window::Window;

pub(super) struct Title {
    /// "stage4 (shadows)", the title's start.
    heading: String,
    /// The title after the last trace.
    traced: String,
    /// What was last said, until the next trace (or, for a mistake, until the texts compile).
    pub(super) status: Option<String>,
    /// How long the last pipeline compiled off the loop took, for the next trace's title.
    pub(super) compile_ms: Option<f64>,
}

impl Title {
    pub(super) fn new(name: &str, title: &str) -> Title {
        Title {
            heading: format!("{name} ({title})"),
            traced: name.to_string(),
            status: None,
            compile_ms: None,
        }
    }

    /// After a trace: the heading, `measured` and the check's line.
    pub(super) fn traced(&mut self, measured: &str, check_line: &str) {
        self.traced = format!("{}  {measured}  |  {check_line}", self.heading);
    }

    /// The check's line `old` at the title's end becomes `new`.
    pub(super) fn replace_check_line(&mut self, old: &str, new: &str) {
        if let Some(start) = self.traced.strip_suffix(old) {
            self.traced = format!("{start}{new}");
        }
    }

    pub(super) fn show(&self, window: &Window, samples: &str) {
        let title = format!("{}  |  {samples}", self.traced);
        match &self.status {
            Some(status) => window.set_title(&format!("{title}  |  {status}")),
            None => window.set_title(&title),
        }
    }

    /// While a pipeline compiles off the loop.
    pub(super) fn show_compiling(&self, window: &Window) {
        window.set_title(&format!("{}  |  compiling a new shader...", self.traced));
    }
}
