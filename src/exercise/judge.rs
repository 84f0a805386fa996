//! The check of an exercise: the learner's module traced beside the course's, in the same run
//! and on the same adapter, in every setup of the exercise; the first setup where they differ
//! is said with where ([`super::where_line`]). Comparing with the course's module rather than a
//! stored image makes the check as strict on any GPU or driver as on the one the snapshots were
//! made on; the snapshots stay the tests' lock on the course itself.

use std::collections::HashMap;

use image::RgbaImage;

use super::where_line::{self, Where};
use super::{Checked, Exercise, Lesson, Sums, guard};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::scene::Scene;
use crate::shader;
use crate::stage::Stage;
use crate::tracer::{RayStats, Tracer};

pub use super::where_line::Closeness;

/// The check's closeness.
pub const CLOSENESS: Closeness = Closeness { channel: 1, pixels: 0 };

/// What the check found.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// The same as the course's in every setup.
    Passed,
    /// naga's reason, with the module and line.
    DoesNotCompile(String),
    /// It compiles, but the device refused to run it: the device's reason.
    DoesNotRun(String),
    /// A pixel's loops ran past the guard's limit in this setup.
    LoopNeverEnds { setup: &'static str },
    /// The image differs in a setup: where, and the three images.
    Differs(Box<Where>),
    /// The image is the course's, but the ray tree is not: more or fewer rays traced.
    RaysDiffer {
        setup: &'static str,
        yours: RayStats,
        course: RayStats,
    },
    /// Stage 1: sums that differ from the course's.
    SumsDiffer {
        setup: &'static str,
        wrong: usize,
        of: usize,
        first: (usize, i32, i32),
    },
}

/// The check's result: the outcome, and the setups that matched before it.
#[derive(Clone, Debug)]
pub struct Verdict {
    pub exercise: &'static str,
    pub outcome: Outcome,
    /// The setups checked and found the same, in order.
    pub matched: Vec<&'static str>,
    /// The learner's image of the first setup, the lecture's view, where it was traced.
    pub first: Option<RgbaImage>,
}

impl Verdict {
    pub fn passes(&self) -> bool {
        matches!(self.outcome, Outcome::Passed)
    }

    /// The setup where the check failed, if it did there.
    pub fn failed_setup(&self) -> Option<&'static str> {
        match &self.outcome {
            Outcome::LoopNeverEnds { setup }
            | Outcome::SumsDiffer { setup, .. }
            | Outcome::RaysDiffer { setup, .. } => Some(setup),
            Outcome::Differs(w) => Some(w.setup),
            Outcome::Passed | Outcome::DoesNotCompile(_) | Outcome::DoesNotRun(_) => None,
        }
    }
}

impl std::fmt::Display for Verdict {
    /// One line: "passed: …", or "not yet: …" with where.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.outcome {
            Outcome::Passed => write!(
                f,
                "passed: the same as the course's in all {} setups ({})",
                self.matched.len(),
                self.matched.join(", ")
            ),
            Outcome::DoesNotCompile(reason) => write!(f, "not yet: it does not compile: {reason}"),
            Outcome::DoesNotRun(reason) => write!(f, "not yet: it compiles, but does not run: {reason}"),
            Outcome::LoopNeverEnds { setup } => write!(
                f,
                "not yet: the loop never ends: does every path pop or break? (in {setup}, a pixel's loops ran past the check's limit, far more turns than the course's ray tree takes)"
            ),
            Outcome::Differs(w) => write!(f, "not yet: {w}"),
            Outcome::RaysDiffer { setup, yours, course } => write!(
                f,
                "not yet: in {setup}, your image is the course's, but your ray tree is not: {yours}, where the course's has {course}{}",
                if yours.total > course.total {
                    " (a ray traced that the course's does not, or a shadow ray counted as the tree's: shadow rays are closest_hit's, not trace's)"
                } else {
                    " (a ray the course's traces is missing)"
                }
            ),
            Outcome::SumsDiffer {
                setup,
                wrong,
                of,
                first: (i, expected, got),
            } => write!(
                f,
                "not yet: in {setup}, {wrong} of {of} sums differ from the course's; the first is sum[{i}]: {got}, where the course's is {expected}"
            ),
        }
    }
}

/// The course's images of one setup: its render and which object each pixel shows.
struct CourseView {
    image: RgbaImage,
    rays: RayStats,
    objects: RgbaImage,
    scene: Scene,
}

/// The tracers of one scene and sky: the course's, the object-id image's and the learner's.
struct Tracers {
    course: Tracer,
    objects: Tracer,
    learner: Tracer,
}

/// Checks exercises on one adapter, keeping the course's images and the tracers between checks
/// (the window, the course runner and the tests check many texts of one exercise).
pub struct Judge<'g> {
    gpu: &'g Gpu,
    course: HashMap<String, CourseView>,
    tracers: HashMap<String, Tracers>,
    /// The learner's image of the setup last checked.
    last_image: Option<RgbaImage>,
}

impl<'g> Judge<'g> {
    pub fn new(gpu: &'g Gpu) -> Judge<'g> {
        Judge {
            gpu,
            course: HashMap::new(),
            tracers: HashMap::new(),
            last_image: None,
        }
    }

    /// Checks `text` as the learner's file of `lesson`'s exercise.
    pub fn check(&mut self, lesson: &Lesson, text: &str) -> Result<Verdict> {
        let exercise = lesson.exercise;
        let mut verdict = Verdict {
            exercise: exercise.name,
            outcome: Outcome::Passed,
            matched: Vec::new(),
            first: None,
        };
        match (exercise.checked, lesson.ray_stage) {
            (Checked::Images(setups), Some(stage)) => {
                for (index, setup) in setups.iter().enumerate() {
                    let outcome = self.check_setup(stage, exercise, index, setup, text)?;
                    if index == 0 {
                        verdict.first = self.last_image.take();
                    }
                    match outcome {
                        Outcome::Passed => verdict.matched.push(setup.name),
                        outcome => {
                            verdict.outcome = outcome;
                            return Ok(verdict);
                        }
                    }
                }
            }
            (Checked::Sums(sums), _) => {
                for s in sums {
                    match check_sums(self.gpu, exercise, s, text)? {
                        Outcome::Passed => verdict.matched.push(s.name),
                        outcome => {
                            verdict.outcome = outcome;
                            return Ok(verdict);
                        }
                    }
                }
            }
            (Checked::Images(_), None) => return Err(Error::runtime("an image exercise needs a ray stage")),
        }
        Ok(verdict)
    }

    /// Checks the learner's file of `lesson`; a missing file is said as an error.
    pub fn check_file(&mut self, lesson: &Lesson) -> Result<Verdict> {
        self.check(lesson, &lesson.exercise.read()?)
    }

    fn check_setup(
        &mut self,
        stage: &'static Stage,
        exercise: &Exercise,
        index: usize,
        setup: &super::Setup,
        text: &str,
    ) -> Result<Outcome> {
        let stage = setup.stage(stage)?;
        let (scene, layers, options) = setup.load(stage)?;
        let tracers_key = format!(
            "{}/{}/{:?}/{}",
            stage.name,
            setup.scene_name(stage),
            setup.sky,
            setup.where_it_is
        );
        let tracers = match self.tracers.entry(tracers_key) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(v) => {
                let tuning = setup.tuning();
                let make = || Tracer::with_tuning(self.gpu, stage.modules, scene.clone(), &layers, tuning);
                let mut objects = make()?;
                let texts = stage
                    .modules
                    .iter()
                    .map(|m| {
                        if m.name == shader::MAIN.name {
                            shader::OBJECT_ID.source
                        } else {
                            m.source
                        }
                        .to_string()
                    })
                    .collect();
                objects.set_texts(texts, &options)?;
                v.insert(Tracers {
                    course: make()?,
                    objects,
                    learner: make()?,
                })
            }
        };
        let course_key = format!("{}/{index}", exercise.name);
        if !self.course.contains_key(&course_key) {
            tracers.course.set_scene(scene.clone())?;
            let course = tracers.course.render(self.gpu, &options)?;
            tracers.objects.set_scene(scene.clone())?;
            let objects = tracers.objects.render(self.gpu, &options)?.image;
            self.course.insert(
                course_key.clone(),
                CourseView {
                    image: course.image,
                    rays: course.rays,
                    objects,
                    scene: scene.clone(),
                },
            );
        }
        let course = &self.course[&course_key];
        let limit = guard::limit(scene.branching(), options.max_depth);
        let guarded = guard::guarded(text, limit);
        let texts: Vec<String> = stage
            .modules
            .iter()
            .map(|m| {
                if m.name == exercise.module {
                    guarded.clone()
                } else {
                    m.source.to_string()
                }
            })
            .collect();
        if tracers.learner.texts() != Some(&texts[..])
            && let Err(e) = tracers.learner.set_texts(texts, &options)
        {
            return Ok(Outcome::DoesNotCompile(e.to_string()));
        }
        tracers.learner.set_scene(scene)?;
        let rendered = match tracers.learner.render(self.gpu, &options) {
            Ok(rendered) => rendered,
            Err(e) => return Ok(Outcome::DoesNotRun(e.to_string())),
        };
        self.last_image = Some(rendered.image.clone());
        if rendered.rays.max >= guard::OVERRUN {
            return Ok(Outcome::LoopNeverEnds { setup: setup.name });
        }
        Ok(
            match where_line::compare(
                setup.name,
                &course.scene,
                &course.image,
                &rendered.image,
                &course.objects,
                CLOSENESS,
            ) {
                Some(w) => Outcome::Differs(Box::new(w)),
                // The same image from another ray tree: rays the cut-off should skip, say.
                None if rendered.rays.total != course.rays.total => Outcome::RaysDiffer {
                    setup: setup.name,
                    yours: rendered.rays,
                    course: course.rays,
                },
                None => Outcome::Passed,
            },
        )
    }
}

/// Stage 1's check of one setup: the learner's sums against the course's shader's.
fn check_sums(gpu: &Gpu, exercise: &Exercise, sums: &Sums, text: &str) -> Result<Outcome> {
    use crate::add;
    let (lhs, rhs) = match sums.len {
        None => (add::LECTURE_LHS.to_vec(), add::LECTURE_RHS.to_vec()),
        Some(len) => add::seeded_arrays(len, 1),
    };
    let course = add::Adder::new(gpu, &[exercise.answer()])?.add(gpu, &lhs, &rhs)?;
    let learner = match add::Adder::from_text(gpu, text) {
        Ok(adder) => adder,
        Err(e) => return Ok(Outcome::DoesNotCompile(e.to_string())),
    };
    let got = match learner.add(gpu, &lhs, &rhs) {
        Ok(got) => got,
        Err(e) => return Ok(Outcome::DoesNotRun(e.to_string())),
    };
    let wrong: Vec<usize> = (0..course.len()).filter(|&i| course[i] != got[i]).collect();
    Ok(match wrong.first() {
        None => Outcome::Passed,
        Some(&i) => Outcome::SumsDiffer {
            setup: sums.name,
            wrong: wrong.len(),
            of: course.len(),
            first: (i, course[i], got[i]),
        },
    })
}
