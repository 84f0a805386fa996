//! The course runner (`cargo run --release --bin course`): every exercise in order with its
//! progress, worked out by checking the learner's files (no record that could drift), and the
//! first one not passed, watched and checked at every save, then the next.

use std::io::BufRead as _;
use std::path::Path;
use std::sync::mpsc;

use super::judge::{Judge, Outcome, Verdict};
use super::{Lesson, all};
use crate::error::{Error, Result};
use crate::gpu::Gpu;

/// Where a learner is with one exercise.
#[derive(Clone, Debug)]
pub enum Progress {
    /// No file, or the starting point as it was made.
    NotStarted,
    NotYet(Box<Verdict>),
    Passed,
}

impl Progress {
    pub fn word(&self) -> &'static str {
        match self {
            Progress::NotStarted => "not started",
            Progress::NotYet(_) => "not yet",
            Progress::Passed => "passed",
        }
    }
}

/// The learner's progress with `lesson`, from its file.
pub fn progress(judge: &mut Judge, lesson: &Lesson) -> Result<Progress> {
    let exercise = lesson.exercise;
    let text = match std::fs::read(exercise.path()) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Progress::NotStarted),
        Err(e) => {
            return Ok(not_yet(
                lesson,
                format!("cannot read {}: {e}", exercise.path().display()),
            ));
        }
        Ok(bytes) => match String::from_utf8(bytes) {
            Ok(text) => text,
            Err(_) => {
                return Ok(not_yet(
                    lesson,
                    format!("{} is not UTF-8 text", exercise.path().display()),
                ));
            }
        },
    };
    if text == exercise.starting_point() {
        return Ok(Progress::NotStarted);
    }
    let verdict = judge.check(lesson, &text)?;
    Ok(if verdict.passes() {
        Progress::Passed
    } else {
        Progress::NotYet(Box::new(verdict))
    })
}

/// "Not yet", for a file that cannot be checked, and why.
fn not_yet(lesson: &Lesson, why: String) -> Progress {
    Progress::NotYet(Box::new(Verdict {
        exercise: lesson.exercise.name,
        outcome: Outcome::DoesNotCompile(why),
        matched: Vec::new(),
        first: None,
    }))
}

/// The first of `lessons` not passed, checking the files up to it; None when all are.
pub fn first_not_passed(lessons: &[Lesson]) -> Result<Option<Lesson>> {
    // A first file not made yet needs no GPU to tell.
    if lessons.first().is_some_and(|l| !l.exercise.started()) {
        return Ok(lessons.first().copied());
    }
    let gpu = Gpu::headless()?;
    let mut judge = Judge::new(&gpu);
    for lesson in lessons {
        if !matches!(progress(&mut judge, lesson)?, Progress::Passed) {
            return Ok(Some(*lesson));
        }
    }
    Ok(None)
}

/// Writes the learner's image, the course's and their difference, of the setup where `verdict`
/// failed, beside the learner's file, and says where; `output` gets the learner's image too.
pub fn write_images(exercise: &super::Exercise, verdict: &Verdict, output: Option<&Path>) -> Result<()> {
    let Outcome::Differs(w) = &verdict.outcome else {
        // No setup failed by its image: --output gets the lecture's view, where there is one.
        match (output, &verdict.first) {
            (Some(path), Some(image)) => {
                crate::png::save(image, path)?;
                println!("{}: the lecture's view as traced: {}", exercise.name, path.display());
            }
            (Some(_), None) => println!(
                "{}: no image to write to --output: {}",
                exercise.name,
                verdict.outcome_word()
            ),
            (None, _) => {}
        }
        return Ok(());
    };
    let mut written = Vec::new();
    for (which, image) in [
        ("yours", &w.yours),
        ("course", &w.course),
        ("difference", &w.difference),
    ] {
        let path = exercise.image_path(which);
        crate::png::save(image, &path)?;
        written.push(path.display().to_string());
    }
    if let Some(path) = output {
        crate::png::save(&w.yours, path)?;
        written.push(path.display().to_string());
    }
    println!(
        "{}: {} as traced, side by side: {}",
        exercise.name,
        w.setup,
        written.join(", ")
    );
    Ok(())
}

impl Verdict {
    /// "passed", "not yet", "does not compile".
    pub fn outcome_word(&self) -> &'static str {
        match self.outcome {
            Outcome::Passed => "it passed",
            Outcome::DoesNotCompile(_) | Outcome::DoesNotRun(_) => "it does not compile or run",
            _ => "not yet",
        }
    }
}

/// `course list` and the runner's start: each exercise with its progress. Checks the files.
pub fn list(judge: &mut Judge, lessons: &[Lesson]) -> Result<Vec<Progress>> {
    let bar = indicatif::ProgressBar::new(lessons.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("checking your files [{bar:30}] {pos}/{len}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut found = Vec::new();
    for lesson in lessons {
        found.push(progress(judge, lesson)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(found)
}

/// The list as the runner prints it: "  5. shadow (stage 4: the shadow ray): passed".
pub fn table(lessons: &[Lesson], progress: &[Progress]) -> String {
    let mut out = String::new();
    for (i, (lesson, p)) in lessons.iter().zip(progress).enumerate() {
        let marker = match p {
            Progress::Passed => "✓",
            Progress::NotYet(_) => "✗",
            Progress::NotStarted => " ",
        };
        out.push_str(&format!(
            "{marker} {:>2}. {:<10} {:<8} {:<48} {}\n",
            i + 1,
            lesson.exercise.name,
            lesson.stage,
            lesson.exercise.title,
            p.word()
        ));
    }
    let passed = progress.iter().filter(|p| matches!(p, Progress::Passed)).count();
    out.push_str(&format!("{passed} of {} passed\n", lessons.len()));
    out
}

/// `course check [NAME…]`: every exercise (or those named) checked headless, a table of their
/// progress and each one's line; Ok only when every one passes.
pub fn check_all(names: &[String]) -> Result<()> {
    let lessons = chosen(names)?;
    let gpu = Gpu::headless()?;
    let mut judge = Judge::new(&gpu);
    let start = std::time::Instant::now();
    let progress = list(&mut judge, &lessons)?;
    print!("{}", table(&lessons, &progress));
    for (lesson, p) in lessons.iter().zip(&progress) {
        if let Progress::NotYet(verdict) = p {
            println!("{}: {verdict}", lesson.exercise.name);
        }
    }
    println!(
        "checked in {:.1} s on {}",
        start.elapsed().as_secs_f64(),
        gpu.describe()
    );
    if progress.iter().all(|p| matches!(p, Progress::Passed)) {
        Ok(())
    } else {
        Err(Error::NotYet)
    }
}

/// The exercises called `names`, in the course's order; all of them for none.
pub fn chosen(names: &[String]) -> Result<Vec<Lesson>> {
    if names.is_empty() {
        return Ok(all());
    }
    for name in names {
        super::find(name)?;
    }
    Ok(all()
        .into_iter()
        .filter(|l| names.iter().any(|n| n == l.exercise.name))
        .collect())
}

/// What the runner waits for: a save, or a line typed.
enum Event {
    Saved,
    Typed(String),
    /// The terminal closed: watch on, until interrupted.
    NoMoreInput,
}

/// `course`: the list, then the first exercise not passed (or `from`), watched and checked at
/// every save; on a pass it offers the next.
pub fn run(from: Option<&str>) -> Result<()> {
    let lessons = all();
    let gpu = Gpu::headless()?;
    let mut judge = Judge::new(&gpu);
    let progress = list(&mut judge, &lessons)?;
    print!("{}", table(&lessons, &progress));
    let mut at = match from {
        Some(name) => lessons.iter().position(|l| l.exercise.name == name).ok_or_else(|| {
            super::find(name)
                .err()
                .unwrap_or_else(|| Error::usage(format!("no exercise {name:?}")))
        })?,
        None => match progress.iter().position(|p| !matches!(p, Progress::Passed)) {
            Some(at) => at,
            None => {
                println!("every exercise passes: well done. `course reset NAME` starts one again.");
                return Ok(());
            }
        },
    };
    let (send, events) = mpsc::channel();
    let dir = super::dir();
    std::fs::create_dir_all(&dir).map_err(|e| Error::runtime(format!("cannot make {}: {e}", dir.display())))?;
    let saves = send.clone();
    let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
        if event.is_ok_and(|e| e.kind.is_modify() || e.kind.is_create()) {
            // An editor's save is a truncate and a write, or a write and a rename.
            std::thread::sleep(std::time::Duration::from_millis(50));
            let _ = saves.send(Event::Saved);
        }
    })
    .map_err(|e| Error::runtime(format!("cannot watch {}: {e}", dir.display())))?;
    use notify::Watcher as _;
    watcher
        .watch(&dir, notify::RecursiveMode::NonRecursive)
        .map_err(|e| Error::runtime(format!("cannot watch {}: {e}", dir.display())))?;
    std::thread::spawn(move || {
        for line in std::io::stdin().lock().lines() {
            let Ok(line) = line else { break };
            if send.send(Event::Typed(line.trim().to_string())).is_err() {
                return;
            }
        }
        let _ = send.send(Event::NoMoreInput);
    });
    loop {
        let lesson = lessons[at];
        let exercise = lesson.exercise;
        println!(
            "\nexercise {} of {}: {} ({}: {})\n{}",
            at + 1,
            lessons.len(),
            exercise.name,
            lesson.stage,
            exercise.title,
            exercise.prepare()?
        );
        println!(
            "each save is checked; type h and Enter for a hint, l for the list, n for the next exercise, q to quit"
        );
        let mut last = std::fs::read_to_string(exercise.path()).unwrap_or_default();
        let mut passed = say(&mut judge, &lesson, &last)?;
        loop {
            match events.recv() {
                Ok(Event::Saved) => {
                    let text = std::fs::read_to_string(exercise.path()).unwrap_or_default();
                    if text == last {
                        continue;
                    }
                    last = text;
                    passed = say(&mut judge, &lesson, &last)?;
                }
                Ok(Event::Typed(line)) => match line.as_str() {
                    "h" => println!("{}", exercise.next_hint()?),
                    "l" => print!("{}", table(&lessons, &list(&mut judge, &lessons)?)),
                    "q" => return Ok(()),
                    "n" | "" if passed || line == "n" => break,
                    _ => println!("h: a hint, l: the list, n: the next exercise, q: quit"),
                },
                Ok(Event::NoMoreInput) => {}
                Err(_) => return Ok(()),
            }
        }
        at += 1;
        if at == lessons.len() {
            println!("that was the last exercise: `course check` checks them all again");
            return Ok(());
        }
    }
}

/// Checks `text` and says the verdict, and what next; whether it passed.
fn say(judge: &mut Judge, lesson: &Lesson, text: &str) -> Result<bool> {
    let exercise = lesson.exercise;
    if !exercise.started() {
        println!(
            "{}: not started: {} is gone (`course reset {}` makes it again)",
            exercise.name,
            exercise.path().display(),
            exercise.name
        );
        return Ok(false);
    }
    if *text == exercise.starting_point() {
        println!("{}: not started: the starting point is as it was made", exercise.name);
        return Ok(false);
    }
    let start = std::time::Instant::now();
    let verdict = judge.check(lesson, text)?;
    println!("{}: {verdict} ({:.1} s)", exercise.name, start.elapsed().as_secs_f64());
    // A file that cannot be written is said, and the runner goes on.
    if let Err(e) = write_images(exercise, &verdict, None) {
        println!("{}: {e}", exercise.name);
    }
    if verdict.passes() {
        println!("press Enter for the next exercise, or q to quit");
    }
    Ok(verdict.passes())
}
