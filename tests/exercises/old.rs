//! The exercises are sound: every ray stage has one; its starting point composes, validates and
//! renders, and does not pass the check; the course's module, the answer, passes it; and a
//! deliberately wrong answer fails it. The check is exact on lavapipe, as the snapshots are.

mod common;

use common::{RAY_STAGES, gpu};
use raystages::Stage;
use raystages::check::{self, Check};
use raystages::exercise::{self, Exercise};

/// The stage's first scene traced at the snapshot's view with `text` as the exercise's module,
/// and checked.
fn check_text(stage: &Stage, exercise: &Exercise, text: &str) -> Check {
    check_module(stage, exercise.module, text)
}

/// The stage's first scene traced at the snapshot's view with `text` as its module `module`.
fn check_module(stage: &Stage, module: &str, text: &str) -> Check {
    check::check_module(gpu(), stage, stage.scenes[0].name, module, text)
        .unwrap_or_else(|e| panic!("{}: {e}", stage.name))
}

fn stage(name: &str) -> &'static Stage {
    RAY_STAGES.iter().copied().find(|s| s.name == name).expect("a stage")
}

/// `text` with `from` replaced by `to`, which must be in it.
fn changed(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?} is not in the module");
    text.replacen(from, to, 1)
}

#[test]
fn every_starting_point_fails_and_every_answer_passes() {
    let stages: Vec<&str> = exercise::EXERCISES.iter().map(|e| e.stage).collect();
    let ray_stages: Vec<&str> = RAY_STAGES.iter().map(|s| s.name).collect();
    assert_eq!(stages, ray_stages, "one exercise per ray stage, in order");
    for exercise in exercise::EXERCISES {
        let stage = stage(exercise.stage);
        assert!(
            stage.modules.contains(&exercise.answer()),
            "{}: {} is not one of its modules",
            stage.name,
            exercise.module
        );
        // The starting point is the course's module but for the functions to write.
        let start = exercise.starting_point();
        assert_eq!(
            exercise::splice(&start, exercise.answer().source),
            format!("{}\n\n{}", exercise.header(), exercise.answer().source),
            "{}: the starting point is the module with only {:?} changed",
            stage.name,
            exercise.functions()
        );
        let failed = check_text(stage, exercise, &start);
        assert!(!failed.passes(), "{}: the starting point passes the check", stage.name);
        let passed = check_text(stage, exercise, exercise.answer().source);
        assert!(passed.passes(), "{}: the answer does not pass: {passed}", stage.name);
    }
}

/// Wrong answers that look right at a glance: the sphere's far root for its near one (in stage
/// 3, whose lighting shows the far side's normals; stage 2's flat colours draw the same
/// silhouette), the mirror ray reflected about the wrong normal, one sky box face mirrored.
#[test]
fn a_wrong_answer_fails_the_check() {
    let wrong = [
        (
            "stage3",
            "sphere",
            "return select(t_near, t_far, *inside);",
            "return select(t_far, t_near, *inside);",
        ),
        (
            "stage8",
            "reflect",
            "reflect(r.dir, h.n)",
            "reflect(r.dir, vec3f(0.0, 1.0, 0.0))",
        ),
        ("stage7", "room", "face == 1u || face == 4u", "face == 4u"),
    ];
    for (name, module, from, to) in wrong {
        let stage = stage(name);
        let answer = stage.modules.iter().find(|m| m.name == module).expect("the module");
        let text = changed(answer.source, from, to);
        let result = check_module(stage, module, &text);
        assert!(!result.passes(), "{name}: {to:?} passes the check");
    }
}

/// The check's count and line: exact on the reference adapter, where one step of one channel
/// fails; under a tolerance, a pixel counts as differing past the tolerance's largest
/// difference (2/255 for stage 6 on OpenGL) even below the 25/255 that counts elsewhere.
#[test]
fn the_check_counts_what_its_tolerance_allows() {
    let lecture = image::RgbaImage::from_pixel(4, 4, image::Rgba([100, 100, 100, 255]));
    let mut off = lecture.clone();
    off.put_pixel(1, 2, image::Rgba([112, 100, 100, 255]));
    assert!(Check::new(&lecture, &lecture, None).passes());
    let exact = Check::new(&lecture, &off, None);
    assert!(!exact.passes());
    assert_eq!(exact.to_string(), "1 pixel differs (largest difference 12/255)");
    let gl = check::opengl_tolerance("stage6");
    let small = Check::new(&lecture, &off, gl);
    assert_eq!((small.differing, small.largest, small.passes()), (1, 12, false));
    let view = check::difference_view(&lecture, &off, gl);
    assert_eq!(
        view.get_pixel(1, 2).0,
        [255, 0, 255, 255],
        "the differing pixel is shown"
    );
    assert_eq!(view.get_pixel(0, 0).0, [33, 33, 33, 255], "the rest is dimmed");
    let wide = Check::new(&lecture, &off, check::opengl_tolerance("stage7"));
    assert!(wide.passes(), "within stage 7's 90 pixels: {wide}");
}

/// A learner's file is current while the code around their functions is the course's module
/// as it is now: the starting point is, and so is it with the answer written in; a file made
/// before the course changed the code around them (stage 7's room once had a `half`) is not,
/// and `--exercise` says so beside keeping it.
#[test]
fn a_file_made_before_the_course_changed_is_told_apart() {
    for e in raystages::exercise::EXERCISES {
        assert!(e.is_current(&e.starting_point()), "{}: the starting point", e.stage);
        let answered = format!("{}\n\n{}", e.header(), e.answer().source);
        assert!(e.is_current(&answered), "{}: the answer written in", e.stage);
        assert!(
            !e.is_current(&format!("{answered}\n// a line the course no longer has\n")),
            "{}",
            e.stage
        );
    }
    let room = raystages::exercise::for_stage("stage7").expect("stage 7's exercise");
    let old = room
        .starting_point()
        .replace("room.mins, room.maxs", "vec3f(-room.half), vec3f(room.half)");
    assert!(!room.is_current(&old));
}
