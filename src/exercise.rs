//! The exercises: for each ray stage, the function the stage adds, to write yourself and have
//! the check ([`crate::check`]) say when it is right. An exercise's stub
//! (`shaders/exercises/stageN.wgsl`) holds the function with what the lecture says to compute
//! and a body that compiles and returns a placeholder; its starting point is the course's
//! module with the stub's function in place of its own. `--exercise` copies the starting point
//! into this checkout's `exercise/` folder, in a file named as the module, and traces it.

use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::shader::{self, Module};

/// One stage's exercise.
#[derive(Clone, Copy, Debug)]
pub struct Exercise {
    pub stage: &'static str,
    /// The module whose function the exercise asks for.
    pub module: &'static str,
    /// The stub: a header that says what to do, a blank line, then the function(s), each with
    /// the lecture's words above it.
    pub stub: &'static str,
}

macro_rules! exercises {
    ($($stage:literal: $module:literal,)*) => {
        /// Every ray stage's exercise, in the lecture's order.
        pub const EXERCISES: &[Exercise] = &[$(Exercise {
            stage: $stage,
            module: $module,
            stub: include_str!(concat!("../shaders/exercises/", $stage, ".wgsl")),
        }),*];
    };
}

exercises! {
    "stage2": "sphere",
    "stage3": "phong",
    "stage4": "shadow",
    "stage5": "oriented",
    "stage6": "texture",
    "stage7": "room",
    "stage8": "reflect",
    "stage9": "refract",
    "stage10": "stack",
}

/// The exercise of the stage named `stage`.
pub fn for_stage(stage: &str) -> Option<&'static Exercise> {
    EXERCISES.iter().find(|e| e.stage == stage)
}

/// Where `--exercise` keeps the learner's files: `RAYSTAGES_EXERCISE`, or this checkout's
/// `exercise/` (which git ignores).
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

    /// The learner's file: `exercise/<module>.wgsl`.
    pub fn path(&self) -> PathBuf {
        dir().join(format!("{}.wgsl", self.module))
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
                "{}: your {} is {}, kept as it is (delete it to start again){}",
                self.stage,
                self.module,
                path.display(),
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
        let parent = path.parent().expect("a file in a folder");
        std::fs::create_dir_all(parent)
            .map_err(|e| Error::runtime(format!("cannot make {}: {e}", parent.display())))?;
        std::fs::write(&path, self.starting_point())
            .map_err(|e| Error::runtime(format!("cannot write {}: {e}", path.display())))?;
        Ok(format!(
            "{}: the exercise is {}: write {} there, and save",
            self.stage,
            path.display(),
            self.functions().join(" and ")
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
                "cannot read {} ({e}); --exercise makes it from the starting point",
                path.display()
            ))
        })
    }
}

/// The top-level functions of a WGSL text, by name, each with the comment lines right above it:
/// from its first comment line to the closing brace at the start of a line.
fn functions(text: &str) -> Vec<(&str, std::ops::Range<usize>)> {
    let mut found = Vec::new();
    let mut offset = 0;
    let mut comment_start = None;
    for line in text.split_inclusive('\n') {
        if line.starts_with("//") {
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
