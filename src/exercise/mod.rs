//! The exercises: each stage declares its own, in the lecture's order, each a function (or a
//! few) of one of its modules to write yourself. An exercise's stub (`shaders/exercises/
//! <name>.wgsl`) holds the function with what the lecture says to compute and a body that
//! compiles; its starting point is the course's module with the stub's function in place of
//! its own, which is copied into this checkout's `exercise/<name>.wgsl` and never overwritten.
//! The check ([`judge`]) traces the learner's module beside the course's in every setup
//! ([`setup`]) and says where they differ; the hints (`shaders/exercises/<name>.hints`) come one
//! at a time, on demand.

pub mod guard;
pub mod judge;
pub mod runner;
pub mod setup;
pub mod spec;
mod staged;
pub mod where_line;

use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::shader::{self, Module};
use crate::stage::Stage;
pub use setup::Setup;
pub use spec::{Checked, Exercise, Sums};

/// One exercise of the course, with the stage it is part of.
#[derive(Clone, Copy, Debug)]
pub struct Lesson {
    /// "stage4".
    pub stage: &'static str,
    /// The ray stage; None for stage 1, which has no scene.
    pub ray_stage: Option<&'static Stage>,
    pub exercise: &'static Exercise,
}

/// Every exercise of the course, in order: stage 1's, then each ray stage's.
pub fn all() -> Vec<Lesson> {
    let first = crate::stages::stage1::EXERCISES.iter().map(|exercise| Lesson {
        stage: crate::stages::STAGE1,
        ray_stage: None,
        exercise,
    });
    first
        .chain(crate::stages::RAY_STAGES.iter().flat_map(|stage| {
            stage.exercises.iter().map(move |exercise| Lesson {
                stage: stage.name,
                ray_stage: Some(*stage),
                exercise,
            })
        }))
        .collect()
}

/// The exercise called `name`, or a one-line error that lists them.
pub fn find(name: &str) -> Result<Lesson> {
    let all = all();
    all.iter().find(|l| l.exercise.name == name).copied().ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|l| l.exercise.name).collect();
        Error::usage(format!(
            "no exercise is called {name:?}; the course has {}",
            names.join(", ")
        ))
    })
}

/// Where the learner's files are: `RAYSTAGES_EXERCISE`, or this checkout's `exercise/` (which
/// git ignores).
pub fn dir() -> PathBuf {
    std::env::var_os("RAYSTAGES_EXERCISE")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::paths::checkout().join("exercise"))
}

impl Exercise {
    /// The course's module the exercise stands for: the answer.
    pub fn answer(&self) -> Module {
        *shader::ALL
            .iter()
            .find(|m| m.name == self.module)
            .expect("an exercise names a module of shader::ALL")
    }

    /// The functions the learner writes, by name.
    pub fn functions(&self) -> Vec<&'static str> {
        functions(self.stub).into_iter().map(|(name, _)| name).collect()
    }

    /// The stub's header: what to do, and how it is checked.
    pub fn header(&self) -> &'static str {
        self.stub.split("\n\n").next().unwrap_or("")
    }

    /// The starting point: the header, then the course's module with the stub's functions in
    /// place of its own.
    pub fn starting_point(&self) -> String {
        format!("{}\n\n{}", self.header(), splice(self.answer().source, self.stub))
    }

    /// The course's answer as a learner's file would hold it: the header, then the module.
    pub fn answered(&self) -> String {
        format!("{}\n\n{}", self.header(), self.answer().source)
    }

    /// The hints, in order.
    pub fn hints(&self) -> Vec<String> {
        self.hints
            .split("\n\n")
            .map(|h| h.split_whitespace().collect::<Vec<_>>().join(" "))
            .filter(|h| !h.is_empty())
            .collect()
    }

    /// The learner's file: `exercise/<name>.wgsl`.
    pub fn path(&self) -> PathBuf {
        self.path_in(&dir())
    }

    /// The learner's file in the exercises' folder `dir`.
    pub fn path_in(&self, dir: &std::path::Path) -> PathBuf {
        dir.join(format!("{}.wgsl", self.name))
    }

    /// The check's images of a setup: `exercise/<name>-yours.png`, `-course.png` and
    /// `-difference.png`.
    pub fn image_path(&self, which: &str) -> PathBuf {
        self.image_path_in(&dir(), which)
    }

    /// [`Exercise::image_path`] in the exercises' folder `dir`.
    pub fn image_path_in(&self, dir: &std::path::Path, which: &str) -> PathBuf {
        dir.join(format!("{}-{which}.png", self.name))
    }

    /// Whether the learner has a file for it.
    pub fn started(&self) -> bool {
        self.path().exists()
    }

    /// Makes the learner's file from the starting point, unless there is one already, which is
    /// kept whatever it holds. Says which, in one line.
    pub fn prepare(&self) -> Result<String> {
        let path = self.path();
        if path.exists() {
            // Around the learner's functions, the file is the course's module as it was when
            // the file was made: say so where the course's has changed since (or the learner's).
            let around = std::fs::read_to_string(&path).is_ok_and(|text| !self.is_current(&text));
            return Ok(format!(
                "{}: your {} is {}, kept as it is (`course reset {}` starts again){}",
                self.name,
                self.functions().join(" and "),
                path.display(),
                self.name,
                if around {
                    format!(
                        "; the code around your {} is not the course's {} now: if it no longer compiles, \
                         copy your function into a fresh starting point",
                        self.functions().join(" and "),
                        self.module
                    )
                } else {
                    String::new()
                }
            ));
        }
        write_new(&path, &self.starting_point())?;
        Ok(format!(
            "{}: the exercise is {}: write {} there, and save",
            self.name,
            path.display(),
            self.functions().join(" and ")
        ))
    }

    /// A fresh starting point, the learner's file kept beside it as `<name>.wgsl.1` (or the
    /// next number free). Says where, in one line.
    pub fn reset(&self) -> Result<String> {
        let path = self.path();
        if !path.exists() {
            return self.prepare();
        }
        let kept = (1..)
            .map(|n| path.with_extension(format!("wgsl.{n}")))
            .find(|p| !p.exists())
            .expect("a free number");
        std::fs::rename(&path, &kept).map_err(|e| {
            Error::runtime(format!(
                "cannot keep {} as {}: {e}; nothing was changed",
                path.display(),
                kept.display()
            ))
        })?;
        write_new(&path, &self.starting_point())?;
        Ok(format!(
            "{}: a fresh starting point is {}; yours is kept as {}",
            self.name,
            path.display(),
            kept.display()
        ))
    }

    /// Whether `text` is the starting point with only the exercise's functions written: the
    /// course's module, as it is now, around them.
    pub fn is_current(&self, text: &str) -> bool {
        let found = functions(text);
        let written: Option<Vec<&str>> = self
            .functions()
            .into_iter()
            .map(|name| found.iter().find(|(n, _)| *n == name).map(|(_, r)| &text[r.clone()]))
            .collect();
        written.is_some_and(|written| {
            text == format!(
                "{}\n\n{}",
                self.header(),
                splice(self.answer().source, &written.join("\n\n"))
            )
        })
    }

    /// The learner's text, as it is now.
    pub fn read(&self) -> Result<String> {
        let path = self.path();
        std::fs::read_to_string(&path).map_err(|e| {
            Error::runtime(format!(
                "cannot read {} ({e}); `course` or --exercise makes it from the starting point",
                path.display()
            ))
        })
    }

    /// The next hint (`--hint`, `course hint`), and how many there are: each call gives the
    /// next, remembered in `exercise/<name>.hint`, and the last again once all are shown.
    pub fn next_hint(&self) -> Result<String> {
        let hints = self.hints();
        let seen_path = dir().join(format!("{}.hint", self.name));
        let seen: usize = std::fs::read_to_string(&seen_path)
            .ok()
            .and_then(|s| s.trim().parse().ok())
            .unwrap_or(0);
        let shown = (seen + 1).min(hints.len());
        let parent = seen_path.parent().expect("a file in a folder");
        std::fs::create_dir_all(parent)
            .and_then(|()| std::fs::write(&seen_path, format!("{shown}\n")))
            .map_err(|e| Error::runtime(format!("cannot write {}: {e}", seen_path.display())))?;
        let more = if shown < hints.len() {
            "; ask again for the next"
        } else {
            ", the last"
        };
        Ok(format!(
            "{} hint {shown} of {}{more}: {}",
            self.name,
            hints.len(),
            hints[shown - 1]
        ))
    }
}

/// Writes a file that must not exist yet, making its folder; one that appeared meanwhile (an
/// editor's, a second runner's) is kept.
fn write_new(path: &std::path::Path, text: &str) -> Result<()> {
    use std::io::Write as _;
    let parent = path.parent().expect("a file in a folder");
    std::fs::create_dir_all(parent).map_err(|e| Error::runtime(format!("cannot make {}: {e}", parent.display())))?;
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .and_then(|mut file| file.write_all(text.as_bytes()))
        .map_err(|e| {
            Error::runtime(format!(
                "cannot write {}: {e}; nothing of yours was changed",
                path.display()
            ))
        })
}

/// The top-level functions of a WGSL text, by name, each with the comment and attribute lines
/// right above it: from its first such line to the closing brace at the start of a line.
fn functions(text: &str) -> Vec<(&str, std::ops::Range<usize>)> {
    let mut found = Vec::new();
    let mut offset = 0;
    let mut comment_start = None;
    for line in text.split_inclusive('\n') {
        if line.starts_with("//") || line.starts_with('@') {
            comment_start.get_or_insert(offset);
        } else if let Some(rest) = line.strip_prefix("fn ") {
            let name = rest.split('(').next().unwrap_or(rest).trim();
            let start = comment_start.unwrap_or(offset);
            let end = text[offset..].find("\n}").map_or(text.len(), |i| offset + i + 2);
            found.push((name, start..end));
            comment_start = None;
        } else {
            comment_start = None;
        }
        offset += line.len();
    }
    found
}

/// `module` with each function of `stub` (and its comment) in place of its own of that name.
pub fn splice(module: &str, stub: &str) -> String {
    let mut text = module.to_string();
    for (name, range) in functions(stub) {
        let own = functions(&text)
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, r)| r)
            .unwrap_or_else(|| panic!("the module has no fn {name}"));
        text.replace_range(own, &stub[range]);
    }
    text
}

/// The course's function `name` of `module`, as the answer's spoiler shows it (no comments).
pub fn function_text(module: &str, name: &str) -> Option<String> {
    functions(module).into_iter().find(|(n, _)| *n == name).map(|(_, r)| {
        module[r]
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n")
    })
}
