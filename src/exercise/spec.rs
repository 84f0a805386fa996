//! What an exercise is, as its stage's file declares it: data only, so that a stage can hold
//! its exercises without reaching the code that checks them.

use super::setup::Setup;

/// One exercise.
#[derive(Clone, Copy, Debug)]
pub struct Exercise {
    /// The learner's file is `exercise/<name>.wgsl`, and `course` calls it so: "shadow".
    pub name: &'static str,
    /// What it asks for, in a few words: "the shadow ray".
    pub title: &'static str,
    /// The module whose function(s) the exercise asks for.
    pub module: &'static str,
    /// The stub: a header that says what to do, a blank line, then the function(s), each with
    /// the lecture's words above it.
    pub stub: &'static str,
    /// The hints, a paragraph each, from a nudge to nearly the answer.
    pub hints: &'static str,
    /// What the check traces, the learner's module and the course's side by side.
    pub checked: Checked,
}

/// What an exercise's check runs.
#[derive(Clone, Copy, Debug)]
pub enum Checked {
    /// A ray stage's image, in each of these setups, the lecture's view first.
    Images(&'static [Setup]),
    /// Stage 1's sums, of each of these arrays.
    Sums(&'static [Sums]),
}

/// Arrays stage 1's check adds: the lecture's own, or `len` seeded random pairs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sums {
    pub name: &'static str,
    /// None for the lecture's arrays.
    pub len: Option<usize>,
}
