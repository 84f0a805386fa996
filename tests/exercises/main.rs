//! The exercises are sound, on lavapipe and on llvmpipe's OpenGL: every starting point fails its
//! check, every course answer passes it, every answer written another way that must be the same
//! passes, and every wrong answer a learner makes fails, named for the mistake. The cases are one
//! file per stage; the judge compares each with the course's module rendered in the same run.

#[path = "../common/mod.rs"]
mod common;
mod stage1;
mod stage10;
mod stage2;
mod stage3;
mod stage4;
mod stage5;
mod stage6;
mod stage7;
mod stage8;
mod stage9;

use raystages::Gpu;
use raystages::exercise::judge::{Judge, Verdict};
use raystages::exercise::{self, Lesson};

/// One answer written into an exercise: the course's module with `edits` made, each
/// `(from, to)` once, where `from` must be in it.
#[derive(Clone, Copy, Debug)]
pub struct Case {
    pub exercise: &'static str,
    /// The mistake, or the way of writing it: "the far root for the near one".
    pub name: &'static str,
    pub edits: &'static [(&'static str, &'static str)],
    /// Whether the check must pass it: an answer written another way, not a mistake.
    pub passes: bool,
    /// What the check's line must say of a wrong answer ("" for nothing in particular).
    pub says: &'static str,
}

/// A mistake: the check must fail it.
pub const fn wrong(exercise: &'static str, name: &'static str, edits: &'static [(&'static str, &'static str)]) -> Case {
    Case {
        exercise,
        name,
        edits,
        passes: false,
        says: "",
    }
}

/// The same answer written another way: the check must pass it.
pub const fn same(exercise: &'static str, name: &'static str, edits: &'static [(&'static str, &'static str)]) -> Case {
    Case {
        exercise,
        name,
        edits,
        passes: true,
        says: "",
    }
}

impl Case {
    /// A mistake whose line must say `says`.
    pub const fn saying(self, says: &'static str) -> Case {
        Case { says, ..self }
    }

    /// The learner's file this case stands for.
    fn text(&self, lesson: &Lesson) -> String {
        let mut text = lesson.exercise.answered();
        for (from, to) in self.edits {
            assert!(
                text.contains(from),
                "{} / {}: {from:?} is not in {}.wgsl",
                self.exercise,
                self.name,
                lesson.exercise.module
            );
            text = text.replacen(from, to, 1);
        }
        text
    }
}

/// Every stage's cases, in the course's order.
fn cases() -> Vec<Case> {
    [
        stage1::CASES,
        stage2::CASES,
        stage3::CASES,
        stage4::CASES,
        stage5::CASES,
        stage6::CASES,
        stage7::CASES,
        stage8::CASES,
        stage9::CASES,
        stage10::CASES,
    ]
    .concat()
}

/// Checks every exercise's starting point, answer and cases on `gpu`; the failures, each a line.
fn check_course(gpu: &Gpu) -> Vec<String> {
    let mut judge = Judge::new(gpu);
    let mut failures = Vec::new();
    let cases = cases();
    // `EXERCISES_ONLY=shadow,offset` checks only those, while writing cases; CI checks all.
    let only = std::env::var("EXERCISES_ONLY").unwrap_or_default();
    let chosen = |name: &str| only.is_empty() || only.split(',').any(|n| n == name);
    for lesson in exercise::all().into_iter().filter(|l| chosen(l.exercise.name)) {
        let e = lesson.exercise;
        let mut check = |what: &str, text: &str| -> Verdict {
            judge
                .check(&lesson, text)
                .unwrap_or_else(|err| panic!("{} ({what}): {err}", e.name))
        };
        let start = check("the starting point", &e.starting_point());
        if start.passes() {
            failures.push(format!("{}: the starting point passes", e.name));
        }
        let answer = check("the course's answer", &e.answered());
        if !answer.passes() {
            failures.push(format!("{}: the course's answer does not pass: {answer}", e.name));
        }
        for case in cases.iter().filter(|c| c.exercise == e.name) {
            let verdict = check(case.name, &case.text(&lesson));
            let line = verdict.to_string();
            if verdict.passes() != case.passes {
                failures.push(format!(
                    "{} / {}: {} ({line})",
                    e.name,
                    case.name,
                    if case.passes {
                        "fails, though it is the same answer"
                    } else {
                        "passes"
                    }
                ));
            } else if !case.says.is_empty() && !line.contains(case.says) {
                failures.push(format!(
                    "{} / {}: the line does not say {:?}: {line}",
                    e.name, case.name, case.says
                ));
            }
        }
    }
    failures
}

#[test]
fn every_case_on_lavapipe() {
    let failures = check_course(common::gpu());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_case_on_opengl() {
    let Some(gl) = common::llvmpipe_gl("the exercises' OpenGL test") else {
        return;
    };
    let failures = check_course(&gl);
    assert!(failures.is_empty(), "on {}:\n{}", gl.describe(), failures.join("\n"));
}

/// Every case names an exercise of the course, and each stage has a case of each kind.
#[test]
fn the_cases_name_exercises() {
    let all = exercise::all();
    for case in cases() {
        assert!(
            all.iter().any(|l| l.exercise.name == case.exercise),
            "{}: no exercise {:?}",
            case.name,
            case.exercise
        );
    }
    for lesson in &all {
        let of = |passes: bool| {
            cases()
                .iter()
                .filter(|c| c.exercise == lesson.exercise.name && c.passes == passes)
                .count()
        };
        assert!(of(false) >= 2, "{}: fewer than two wrong answers", lesson.exercise.name);
        assert!(of(true) >= 1, "{}: no answer written another way", lesson.exercise.name);
    }
}

/// The starting point is the course's module but for the functions to write, and a file with
/// the answer written in is current, while one with code the course no longer has is not.
#[test]
fn the_starting_point_is_the_module_with_the_functions_stubbed() {
    for lesson in exercise::all() {
        let e = lesson.exercise;
        let start = e.starting_point();
        assert_eq!(
            exercise::splice(&start, e.answer().source),
            e.answered(),
            "{}: the starting point is the module with only {:?} changed",
            e.name,
            e.functions()
        );
        assert!(e.is_current(&start), "{}: the starting point", e.name);
        assert!(e.is_current(&e.answered()), "{}: the answer written in", e.name);
        let stale = format!("{}\n// a line the course no longer has\n", e.answered());
        assert!(!e.is_current(&stale), "{}", e.name);
    }
}

/// WGSL's own functions and types, which a starting point need not name.
const BUILT_INS: &[&str] = &[
    "abs",
    "all",
    "any",
    "array",
    "arrayLength",
    "bool",
    "ceil",
    "clamp",
    "cos",
    "cross",
    "distance",
    "dot",
    "exp",
    "f32",
    "floor",
    "fract",
    "i32",
    "length",
    "mat3x3f",
    "mat4x4f",
    "max",
    "min",
    "mix",
    "normalize",
    "pow",
    "reflect",
    "refract",
    "round",
    "select",
    "sign",
    "sin",
    "sqrt",
    "step",
    "textureSampleLevel",
    "transpose",
    "u32",
    "vec2",
    "vec2f",
    "vec2u",
    "vec3",
    "vec3f",
    "vec3u",
    "vec4",
    "vec4f",
    "vec4u",
    "if",
    "for",
    "while",
    "return",
];

/// The names an answer's function uses that a learner must be told: the fields it reads
/// (`h.n`, `m.refract`), past swizzles, and the functions and constructors it calls, past
/// WGSL's own.
fn needed_names(function: &str) -> Vec<String> {
    let mut names = Vec::new();
    let bytes = function.as_bytes();
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut i = 0;
    while i < bytes.len() {
        if !word(bytes[i]) || (i > 0 && word(bytes[i - 1])) {
            i += 1;
            continue;
        }
        let end = (i..bytes.len()).find(|&j| !word(bytes[j])).unwrap_or(bytes.len());
        let name = &function[i..end];
        let field = i > 0 && bytes[i - 1] == b'.' && i > 1 && word(bytes[i - 2]);
        let call = bytes.get(end) == Some(&b'(');
        let swizzle = name.len() <= 4 && name.chars().all(|c| "xyzwrgba".contains(c));
        let numeric = name.starts_with(|c: char| c.is_ascii_digit());
        if ((field && !swizzle) || (call && !BUILT_INS.contains(&name))) && !numeric && !names.iter().any(|n| n == name)
        {
            names.push(name.to_string());
        }
        i = end;
    }
    names
}

/// Each starting point names every field, helper and constructor its answer needs, and its
/// words spell out none of the answer's lines, which are the last hint's to give.
#[test]
fn every_starting_point_names_what_its_answer_needs() {
    let mut missing = Vec::new();
    for lesson in exercise::all() {
        let e = lesson.exercise;
        for function in e.functions() {
            let answer = exercise::function_text(e.answer().source, function).expect("the answer's function");
            // The function's own name and signature are the stub's too.
            let body = answer.split_once('{').map_or("", |(_, b)| b);
            for name in needed_names(body) {
                if !e.stub.contains(&name) {
                    missing.push(format!("{}: the starting point does not name `{name}`", e.name));
                }
            }
            // What the stub's comments say, as one line of words.
            let said: String = e
                .stub
                .lines()
                .filter_map(|l| l.trim().strip_prefix("//"))
                .collect::<Vec<_>>()
                .join(" ")
                .replace('`', "")
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ");
            for line in body
                .lines()
                .map(str::trim)
                .filter(|l| l.len() >= 20 && !l.starts_with("//"))
            {
                let line = line.split_whitespace().collect::<Vec<_>>().join(" ");
                if said.contains(line.trim_end_matches(['{', ';']).trim_end()) {
                    missing.push(format!(
                        "{}: the starting point's words give the answer's line {line:?}",
                        e.name
                    ));
                }
            }
        }
        assert!(e.hints().len() >= 2, "{}: fewer than two hints", e.name);
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// Every image exercise is checked first in the lecture's view, at the lecture's size, and in at
/// least three more setups.
#[test]
fn every_exercise_starts_in_the_lectures_view() {
    use raystages::exercise::setup::{Camera, LECTURE};
    for lesson in exercise::all() {
        let exercise::Checked::Images(setups) = lesson.exercise.checked else {
            continue;
        };
        let first = setups[0];
        assert!(
            first.camera == Camera::Lecture
                && first.size == LECTURE.size
                && first.light.is_none()
                && first.placement.is_home(),
            "{}: the first setup, {:?}, is not the lecture's view",
            lesson.exercise.name,
            first.name
        );
        assert!(setups.len() >= 4, "{}: {} setups", lesson.exercise.name, setups.len());
    }
}
