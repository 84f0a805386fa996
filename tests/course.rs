//! The course runner and `--exercise` from the command line, as a learner meets them: progress
//! from the files, resets that keep the old file, hints one at a time, and checks that say
//! where, write the three images, catch a loop that never ends and exit 1 for "not yet".

use std::io::{BufRead as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use raystages::exercise::{self, Exercise};

/// A scratch folder of the test's own, for the learner's files.
fn scratch(what: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("raystages-course-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("make the test folder");
    dir
}

/// `bin` run with its exercises in `dir`, and no display.
fn command(bin: &str, dir: &Path) -> Command {
    let mut cmd = Command::new(bin);
    cmd.current_dir(dir)
        .env("RAYSTAGES_EXERCISE", dir)
        .env("XDG_RUNTIME_DIR", dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    cmd
}

fn run(bin: &str, dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let out: Output = command(bin, dir).args(args).output().expect("runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const COURSE: &str = env!("CARGO_BIN_EXE_course");

fn exercise(name: &str) -> &'static Exercise {
    exercise::find(name).expect("an exercise").exercise
}

/// A fresh clone: every exercise is not started, and `course check` exits 1. With each working
/// file holding the course's answer, every one passes and it exits 0.
#[test]
fn course_check_on_a_fresh_clone_and_with_every_answer() {
    let dir = scratch("check");
    let (code, out, err) = run(COURSE, &dir, &["check"]);
    assert_eq!(code, Some(1), "{out}{err}");
    let all = exercise::all();
    assert!(out.contains(&format!("0 of {} passed", all.len())), "{out}");
    assert_eq!(out.matches("not started").count(), all.len(), "{out}");
    assert!(!err.contains("error"), "not yet is a result, not an error: {err}");
    for lesson in &all {
        std::fs::write(lesson.exercise.path_in(&dir), lesson.exercise.answered()).expect("write");
    }
    let (code, out, err) = run(COURSE, &dir, &["check"]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains(&format!("{0} of {0} passed", all.len())), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `course reset` keeps the learner's file beside the fresh one, under the next free number;
/// a second start on a file that holds a right answer keeps it as it is.
#[test]
fn the_learners_file_is_never_overwritten() {
    let dir = scratch("keep");
    let shadow = exercise("shadow");
    let file = shadow.path_in(&dir);
    std::fs::write(&file, shadow.answered()).expect("write the answer");
    let stage4 = env!("CARGO_BIN_EXE_stage4");
    let (code, out, _) = run(
        stage4,
        &dir,
        &["--exercise", "shadow", "--headless", "--output", "mine.png"],
    );
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("kept as it is"), "{out}");
    let mine = image::open(dir.join("mine.png")).expect("--output gets the lecture's view on a pass too");
    assert_eq!((mine.width(), mine.height()), (512, 512));
    assert_eq!(std::fs::read_to_string(&file).expect("kept"), shadow.answered());
    for n in 1..=2 {
        let (code, out, err) = run(COURSE, &dir, &["reset", "shadow"]);
        assert_eq!(code, Some(0), "{out}{err}");
        let kept = dir.join(format!("shadow.wgsl.{n}"));
        assert!(out.contains(&kept.display().to_string()), "{out}");
        let expected = if n == 1 {
            shadow.answered()
        } else {
            shadow.starting_point()
        };
        assert_eq!(std::fs::read_to_string(&kept).expect("kept"), expected);
        assert_eq!(std::fs::read_to_string(&file).expect("fresh"), shadow.starting_point());
    }
    let (code, _, err) = run(COURSE, &dir, &["reset", "no-such"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("no exercise is called \"no-such\"; the course has add, grid"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Hints come one at a time, remembered per exercise, the last again once all are shown; the
/// stage's `--hint` and `course hint` share the count.
#[test]
fn hints_come_one_at_a_time() {
    let dir = scratch("hints");
    let room = exercise("room");
    let hints = room.hints();
    assert!(hints.len() >= 2, "room has {} hints", hints.len());
    let stage7 = env!("CARGO_BIN_EXE_stage7");
    for (i, hint) in hints.iter().enumerate() {
        let (code, out, err) = if i % 2 == 0 {
            run(COURSE, &dir, &["hint", "room"])
        } else {
            run(stage7, &dir, &["--exercise", "room", "--hint"])
        };
        assert_eq!(code, Some(0), "{err}");
        assert!(
            out.contains(&format!("room hint {} of {}", i + 1, hints.len())),
            "{out}"
        );
        assert!(out.contains(hint.as_str()), "hint {}: {out}", i + 1);
    }
    let (_, out, _) = run(COURSE, &dir, &["hint", "room"]);
    assert!(
        out.contains(&format!("hint {0} of {0}, the last", hints.len())),
        "{out}"
    );
    // Another exercise's count is its own.
    let (_, out, _) = run(COURSE, &dir, &["hint", "shadow"]);
    assert!(out.contains("shadow hint 1 of"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A failing headless check names the setup, the box, the objects and the channel, and writes
/// the learner's image, the course's and their difference (and `--output`'s copy): stage 7's
/// face 5 mirrored is found looking back at the labelled sky, on face 5. "Not yet" is a result:
/// exit 1, no "error:".
#[test]
fn a_failing_check_says_where_and_writes_the_images() {
    let dir = scratch("where");
    let room = exercise("room");
    let wrong = room
        .answered()
        .replacen("face == 1u || face == 4u", "face == 1u || face == 4u || face == 5u", 1);
    assert_ne!(wrong, room.answered(), "room.wgsl is not as this test expects");
    std::fs::write(room.path_in(&dir), wrong).expect("write");
    let output = dir.join("mine.png");
    let stage7 = env!("CARGO_BIN_EXE_stage7");
    let (code, out, err) = run(
        stage7,
        &dir,
        &[
            "--exercise",
            "room",
            "--headless",
            "--output",
            output.to_str().expect("a path"),
        ],
    );
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(!err.contains("error"), "{err}");
    let line = out
        .lines()
        .find(|l| l.contains("not yet"))
        .unwrap_or_else(|| panic!("{out}"));
    for words in [
        "in the labelled sky, looking back",
        "pixels differ (x ",
        "on the sky box's face 5",
        "in every channel (yours ",
    ] {
        assert!(line.contains(words), "{words:?} is not in {line}");
    }
    // The README quotes this line as lavapipe says it.
    if line.contains("llvmpipe") && line.contains("(Vulkan)") {
        let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).expect("README");
        let quoted = readme
            .lines()
            .find(|l| l.starts_with("room: not yet:"))
            .expect("the README's line");
        assert!(
            line.starts_with(quoted),
            "the README quotes {quoted:?}, lavapipe says {line:?}"
        );
    }
    for which in ["yours", "course", "difference"] {
        let path = room.image_path_in(&dir, which);
        assert!(out.contains(&path.display().to_string()), "{out}");
        let image = image::open(&path).expect("written").into_rgba8();
        assert_eq!(image.dimensions(), (256, 256), "{which}");
    }
    assert!(output.exists(), "--output is written too");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A walk that never pops is stopped by the check's loop guard and said in one line, in well
/// under ten seconds on lavapipe; a type error gives naga's reason.
#[test]
fn a_loop_that_never_ends_and_a_type_error_are_said() {
    let dir = scratch("loop");
    let stack = exercise("stack");
    let file = stack.path_in(&dir);
    let never_pops = stack.answered().replacen("e = pop();", "", 1);
    assert_ne!(never_pops, stack.answered(), "stack.wgsl is not as this test expects");
    std::fs::write(&file, never_pops).expect("write");
    let start = Instant::now();
    let (code, out, err) = run(COURSE, &dir, &["check", "stack"]);
    let seconds = start.elapsed().as_secs_f64();
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(
        out.contains("the loop never ends: does every path pop or break?"),
        "{out}"
    );
    assert!(seconds < 10.0, "the loop took {seconds:.1} s to be caught");
    let typo = stack
        .answered()
        .replacen("let w = e.weight * lit(e.ray, h);", "let w = e.weight * h.material;", 1);
    std::fs::write(&file, typo).expect("write");
    let (_, out, _) = run(COURSE, &dir, &["check", "stack"]);
    assert!(
        out.contains("does not compile: stack.wgsl line")
            && out.contains("Operation Multiply can't work with a vec3<f32> and a u32"),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same image from another ray tree is not the answer: a shadow ray traced with `trace`,
/// which counts it as one of the tree's, gives the course's image and still fails, saying so.
#[test]
fn the_same_image_from_another_ray_tree_fails() {
    let dir = scratch("rays");
    let shadow = exercise("shadow");
    let traced = shadow
        .answered()
        .replacen("closest_hit(shadow_ray)", "trace(shadow_ray)", 1);
    assert_ne!(traced, shadow.answered(), "shadow.wgsl is not as this test expects");
    std::fs::write(shadow.path_in(&dir), traced).expect("write");
    let (code, out, err) = run(COURSE, &dir, &["check", "shadow"]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(
        out.contains("in the lecture's view, your image is the course's, but your ray tree is not: 1.22 rays per pixel (max 2), where the course's has 1.00"),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Stage 1's exercises run from its binary, with no scene: the starting point fails, the
/// answer passes.
#[test]
fn stage1_has_exercises() {
    let dir = scratch("stage1");
    let stage1 = env!("CARGO_BIN_EXE_stage1");
    let (code, out, err) = run(stage1, &dir, &["--exercise", "add"]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("sums differ from the course's"), "{out}");
    let add = exercise("add");
    std::fs::write(add.path_in(&dir), add.answered()).expect("write");
    let (code, out, _) = run(stage1, &dir, &["--exercise", "add"]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("passed"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The runner: it starts the first exercise not passed, checks each save, and on a pass offers
/// the next, which Enter starts.
#[test]
fn the_runner_checks_each_save_and_goes_on() {
    let dir = scratch("runner");
    let mut child = command(COURSE, &dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("runs");
    let mut stdin = child.stdin.take().expect("stdin");
    let (lines, read) = std::sync::mpsc::channel();
    let stdout = child.stdout.take().expect("stdout");
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if lines.send(line).is_err() {
                break;
            }
        }
    });
    let mut said = String::new();
    let mut wait_for = |words: &str| {
        let deadline = Instant::now() + Duration::from_secs(60);
        while !said.contains(words) {
            let left = deadline.saturating_duration_since(Instant::now());
            match read.recv_timeout(left) {
                Ok(line) => {
                    said.push_str(&line);
                    said.push('\n');
                }
                Err(_) => panic!("no {words:?} in:\n{said}"),
            }
        }
        std::mem::take(&mut said)
    };
    let first = wait_for("exercise 1 of");
    assert!(first.contains("add"), "{first}");
    wait_for("not started");
    let add = exercise("add");
    std::fs::write(add.path_in(&dir), add.answered()).expect("save the answer");
    wait_for("add: passed");
    writeln!(stdin, "h").expect("type");
    wait_for("add hint 1 of");
    writeln!(stdin).expect("type");
    let next = wait_for("exercise 2 of");
    assert!(next.contains("grid"), "{next}");
    writeln!(stdin, "q").expect("type");
    let status = child.wait().expect("ends");
    assert!(status.success());
    let _ = std::fs::remove_dir_all(&dir);
}

/// `RAYSTAGES_SHADERS`: a headless render traces the modules in that folder, as `--watch` does.
#[test]
fn headless_renders_trace_edited_modules() {
    let dir = scratch("shaders");
    let color = raystages::shader::COLOR.source;
    let albedo = "return material(h.material).color;";
    assert!(color.contains(albedo), "color.wgsl is not as this test expects");
    std::fs::write(
        dir.join("color.wgsl"),
        color.replacen(albedo, "return vec3f(0.0, 0.0, 1.0);", 1),
    )
    .expect("write");
    let out = command(env!("CARGO_BIN_EXE_stage2"), &dir)
        .env("RAYSTAGES_SHADERS", &dir)
        .args(["--headless", "--output", "blue.png", "--width", "64", "--height", "64"])
        .output()
        .expect("runs");
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{said}");
    assert!(said.contains("edited: color"), "{said}");
    let image = image::open(dir.join("blue.png")).expect("written").into_rgba8();
    let red = image.pixels().filter(|p| p[0] > 100).count();
    let blue = image.pixels().filter(|p| p[2] > 200 && p[0] == 0).count();
    assert_eq!(red, 0, "the sphere is blue now");
    assert!(blue > 300, "{blue} blue pixels");
    let _ = std::fs::remove_dir_all(&dir);
}
