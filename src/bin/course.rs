//! The course runner: `cargo run --release --bin course`. Lists every exercise with your
//! progress, then starts the first not passed, checks it at every save, and offers the next.

use clap::{Arg, ArgAction, Command};
use raystages::exercise::{self, runner};
use raystages::{Error, Result};

fn command() -> Command {
    let names = || {
        exercise::all()
            .iter()
            .map(|l| l.exercise.name)
            .collect::<Vec<_>>()
            .join(", ")
    };
    Command::new("course")
        .about("raystages' course runner: every exercise of stages 1 to 10 in the lecture's order, checked as you save")
        .long_about(format!(
            "raystages' course runner. With no command: lists every exercise with your progress (worked out by \
             checking your files in {}), starts the first one not passed, checks it at every save, and on a pass \
             offers the next. Type h and Enter for a hint, l for the list, n to go on, q to quit.\n\nThe exercises: {}",
            exercise::dir().display(),
            names()
        ))
        .arg(
            Arg::new("from")
                .long("from")
                .value_name("EXERCISE")
                .help("Start at this exercise rather than the first not passed"),
        )
        .subcommand(Command::new("list").about("Every exercise in order: not started, not yet, or passed (checks your files)"))
        .subcommand(
            Command::new("hint")
                .about("The next hint for an exercise (the first not passed when none is named); each call gives the next")
                .arg(Arg::new("exercise").value_name("EXERCISE")),
        )
        .subcommand(
            Command::new("reset")
                .about("A fresh starting point for an exercise; your file is kept beside it, as <name>.wgsl.1 (or the next free number)")
                .arg(Arg::new("exercise").value_name("EXERCISE").required(true)),
        )
        .subcommand(
            Command::new("check")
                .about("Checks every exercise (or those named) headless: a table, each failing one's line, and exit 0 only when all pass")
                .arg(Arg::new("exercise").value_name("EXERCISE").action(ArgAction::Append)),
        )
}

fn main() {
    raystages::exit_on_error("course", run(std::env::args_os()))
}

fn run(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<()> {
    let Some(matches) = raystages::cli::matches(command(), args)? else {
        return Ok(());
    };
    let named = |m: &clap::ArgMatches| m.get_one::<String>("exercise").map(|n| exercise::find(n)).transpose();
    match matches.subcommand() {
        Some(("list", _)) => {
            let lessons = exercise::all();
            let gpu = raystages::Gpu::headless()?;
            let mut judge = exercise::judge::Judge::new(&gpu);
            let progress = runner::list(&mut judge, &lessons)?;
            print!("{}", runner::table(&lessons, &progress));
            Ok(())
        }
        Some(("hint", m)) => {
            let lesson = match named(m)? {
                Some(lesson) => lesson,
                None => runner::first_not_passed(&exercise::all())?.ok_or_else(|| {
                    Error::usage("every exercise passes; name one for its hints: course hint EXERCISE")
                })?,
            };
            println!("{}", lesson.exercise.next_hint()?);
            Ok(())
        }
        Some(("reset", m)) => {
            let lesson = named(m)?.expect("required");
            println!("{}", lesson.exercise.reset()?);
            Ok(())
        }
        Some(("check", m)) => {
            let names: Vec<String> = m
                .get_many::<String>("exercise")
                .map(|v| v.cloned().collect())
                .unwrap_or_default();
            runner::check_all(&names)
        }
        _ => {
            let from = matches.get_one::<String>("from");
            if let Some(name) = from {
                exercise::find(name)?;
            }
            runner::run(from.map(String::as_str))
        }
    }
}
