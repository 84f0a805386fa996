//! The window, under Xvfb: a stage shows frames through the test hook through a storm of resizes
//! (1 x 1 and 0 x 0 included), and its last presented frame must equal the headless render at
//! that size; and a window unmapped and mapped again (minimised and restored), then covered and
//! uncovered, shows the image again.

mod common;

use raystages::Method;
use std::process::Command;

#[test]
fn window_frames_match_the_headless_render() {
    if !common::has_xvfb() || !common::has_tools(&["timeout"], "apt-get install coreutils") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    // A storm of resizes, a frame apart: tiny, empty (minimised), odd and large, then the last.
    let sizes = [
        "300x200", "1x1", "0x0", "640x480", "7x3", "1x1", "513x257", "0x0", "1024x16", "16x1024", "301x203", "320x240",
    ];
    let resizes: String = sizes.iter().map(|s| format!(" --resize {s}")).collect();
    let script = format!(r#""$1" --frames 20{resizes} --screenshot "$2" > "$3""#);
    let (out, frames) = drive(&script, env!("CARGO_BIN_EXE_stage4"), &dir);
    assert_ran(&out, &frames, "the window run");
    let shown = image::open(dir.join("shot.png")).expect("a screenshot").into_rgba8();
    let (w, h) = shown.dimensions();
    assert_eq!((w, h), (320, 240), "the last resize took effect");
    let headless = common::render(&common::stages::stage4::STAGE, "lecture", w, h).image;
    assert_shows(&shown, &headless, "the window after the resizes");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The window showed `headless`: exactly on the reference adapter, within a FLIP mean of 0.01
/// elsewhere.
fn assert_shows(shown: &image::RgbaImage, headless: &image::RgbaImage, what: &str) {
    if common::gpu().is_reference() {
        let differing = if shown.dimensions() == headless.dimensions() {
            shown.pixels().zip(headless.pixels()).filter(|(a, b)| a != b).count()
        } else {
            usize::MAX
        };
        assert!(
            shown == headless,
            "{what} shows something other than the headless render: {:?} against {:?}, {differing} pixels differ",
            shown.dimensions(),
            headless.dimensions()
        );
    } else {
        let d = raystages_lab::compare::compare(headless, shown);
        assert!(
            d.flip_mean < 0.01,
            "{what} against the headless render: FLIP {}",
            d.flip_mean
        );
    }
}

/// Minimise and restore (unmap and map, since Xvfb has no window manager), then cover with
/// another window and uncover: each must present the image again, so the frame count reaches 3
/// without anything changing, and the third frame is the headless render. A window that stays
/// black after an expose never presents again, and the run times out.
#[test]
fn the_window_repaints_after_restore_and_uncover() {
    if !common::has_xvfb() || !common::has_tools(&["xdotool", "xlogo", "timeout"], "apt-get install xdotool x11-apps") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-expose-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let shot = dir.join("shot.png");
    // Each step waits for the frame before it, so that no two exposes merge into one redraw.
    let script = r#"
        "$1" --width 320 --height 240 --converge 1 --frames 3 --screenshot "$2" > "$3" &
        app=$!
        until grep -q "frame 1 presented" "$3"; do sleep 0.1; done
        win=$(xdotool search --name stage4 | head -n 1)
        xdotool windowunmap --sync "$win"
        xdotool windowmap --sync "$win"
        until grep -q "frame 2 presented" "$3"; do sleep 0.1; done
        xlogo -geometry 400x400+0+0 2>/dev/null &
        cover=$!
        xdotool search --sync --onlyvisible --name xlogo > /dev/null
        kill "$cover"
        wait "$app"
    "#;
    let (out, frames) = drive(script, env!("CARGO_BIN_EXE_stage4"), &dir);
    assert_ran(&out, &frames, "the window that must present again after an expose");
    assert!(frames.contains("frame 3 presented"), "{frames}");
    let shown = image::open(&shot).expect("a screenshot").into_rgba8();
    let headless = common::render(&common::stages::stage4::STAGE, "lecture", 320, 240).image;
    assert_shows(&shown, &headless, "the repainted window");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A deeper stack needs a new shader, which can take seconds to compile at the deepest depths:
/// `]` in the window compiles it on another thread and keeps presenting the last image
/// meanwhile ("while compiling"), then traces the new depth, which must be the headless render
/// at that depth. A window that compiled on its own thread would never present a frame while
/// compiling, and the run would time out.
#[test]
fn a_new_depth_compiles_without_freezing_the_window() {
    let Some(pressed) = press(
        "depth",
        env!("CARGO_BIN_EXE_stage10"),
        "--width 160 --height 120 --depth 6 --threshold 0 --converge 1",
        "frame 1 presented",
        "bracketright",
        r#"sed -n '/while compiling/,$p' "$3" | grep -v "while compiling" | grep -q presented"#,
    ) else {
        return;
    };
    let frames = &pressed.frames;
    assert!(frames.contains("presented while compiling"), "{frames}");
    let stage = &common::stages::stage10::STAGE;
    let mut tracer = common::tracer(stage, "combined");
    let options = raystages::RenderOptions {
        width: 160,
        height: 120,
        max_depth: 7,
        threshold: 0.0,
        ..raystages::RenderOptions::default()
    };
    let headless = tracer.render(common::gpu(), &options).expect("renders").image;
    assert_shows(
        &pressed.shown,
        &headless,
        &format!("the window at depth 7 (frames: {frames:?})"),
    );
    pressed.done();
}

/// F moves the scene ten times farther: the window traces it there, by the robust method, and
/// its line counts the pixels that differ from the same view at home, by that method and by the
/// lecture's, as the headless renders count them.
#[test]
fn f_moves_the_scene_farther_and_counts_what_changed() {
    // The first frame says it counts once the view at home compiles (off the loop); a later
    // one counts; F then compiles the new objects, and a frame after counts there.
    let Some(pressed) = press(
        "far-window",
        env!("CARGO_BIN_EXE_stage4"),
        "--width 160 --height 120 --far 10000 --converge 1 --method robust",
        "presented; far 1e4, scale 1: [0-9]",
        "f",
        r#"grep -q "presented; far 1e5, scale 1: [0-9]" "$3""#,
    ) else {
        return;
    };
    let stage = &common::stages::stage4::STAGE;
    let (home, layers) = stage.scenes[0].load(None).expect("loads");
    let by = |method| raystages::RenderOptions {
        width: 160,
        height: 120,
        method,
        ..raystages::RenderOptions::default()
    };
    let render = |scene: &raystages::Scene, method| common::render_scene(stage, scene.clone(), &layers, &by(method));
    let placed = home.placed(raystages::Placement { far: 1e5, scale: 1.0 });
    let moved = |method| {
        let (at_home, far) = (render(&home, method), render(&placed, method));
        (raystages::placement::moved_pixels(&at_home, &far), at_home, far)
    };
    let ((robust, at_home, far), (lecture, _, _)) = (moved(Method::Robust), moved(Method::Lecture));
    let line = raystages::placement::moved_line(&at_home, &far) + &raystages::placement::methods_line(robust, lecture);
    let frames = &pressed.frames;
    assert!(
        frames.contains(
            "frame 1 presented; far 1e4, scale 1: counting what moving changed once the view at home compiles"
        ),
        "{frames}"
    );
    assert!(
        frames.contains(&format!(" presented; far 1e5, scale 1: {line}")),
        "{line}\n{frames}"
    );
    assert_shows(&pressed.shown, &far, "the window at far 1e5");
    pressed.done();
}

/// L shows the sky box's labelled faces in place of the sea's, as `--sky labelled` renders them.
#[test]
fn l_switches_to_the_labelled_sky() {
    // At the lecture's size, so that the check's line tells the labelled sky from the sea.
    let Some(pressed) = press(
        "sky-window",
        env!("CARGO_BIN_EXE_stage7"),
        "--converge 1",
        "frame 1 presented",
        "l",
        r#"grep -q "presented; off the lecture's view" "$3""#,
    ) else {
        return;
    };
    assert!(
        pressed.frames.contains("presented; off the lecture's view"),
        "{}",
        pressed.frames
    );
    let stage = &common::stages::stage7::STAGE;
    let (scene, layers) = stage.scenes[0]
        .load_with(None, raystages::sky::Sky::Labelled)
        .expect("loads");
    let options = raystages::RenderOptions::default();
    let labelled = common::render_scene(stage, scene, &layers, &options);
    assert_shows(&pressed.shown, &labelled, "the window after L");
    pressed.done();
}

/// Left alone, the window converges: after N frames it shows the mean of N samples per pixel,
/// the image `--samples N` renders headless within a stated tolerance (the two put the samples
/// in strata of the same size, at other points in them), and nearer it than the first frame is,
/// and nearer after 16 frames than after 4.
#[test]
fn the_window_converges_to_the_samples_render() {
    if !common::has_xvfb() || !common::has_tools(&["timeout"], "apt-get install coreutils") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-converge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let stage = &common::stages::stage5::STAGE;
    let render = |samples| {
        let options = raystages::RenderOptions {
            width: 256,
            height: 256,
            samples,
            ..raystages::RenderOptions::default()
        };
        common::tracer(stage, "lecture")
            .render(common::gpu(), &options)
            .expect("renders")
            .image
    };
    let first = render(1);
    // Measured: FLIP 0.0059 after 4 frames and 0.0022 after 16 (the first frame is 0.0145 from
    // both); the bounds are about 1.5 times those.
    let mut last = f32::MAX;
    for (n, flip_bound) in [(4, 0.0088), (16, 0.0033)] {
        let script = format!(r#""$1" --width 256 --height 256 --frames {n} --screenshot "$2" > "$3""#);
        let (out, frames) = drive(&script, env!("CARGO_BIN_EXE_stage5"), &dir);
        assert_ran(&out, &frames, "the converging window");
        assert!(
            frames.contains(&format!("frame {n} presented; ")) && frames.contains(&format!("; {n} samples")),
            "{frames}"
        );
        let shown = image::open(dir.join("shot.png")).expect("a screenshot").into_rgba8();
        let samples = render(n);
        let d = raystages_lab::compare::compare(&samples, &shown).flip_mean;
        let from_first = raystages_lab::compare::compare(&samples, &first).flip_mean;
        println!("the window after {n} frames: FLIP {d:.5} from --samples {n} (the first frame {from_first:.5})");
        assert!(
            d <= flip_bound,
            "after {n} frames: FLIP {d} from --samples {n}, above {flip_bound}"
        );
        assert!(
            d < from_first && d < last,
            "after {n} frames: FLIP {d}, not converging (the first frame {from_first})"
        );
        last = d;
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A key pressed in a stage's window ([`press_then_close`]), in a test folder of its own.
struct Pressed {
    dir: std::path::PathBuf,
    frames: String,
    /// The last frame the window presented.
    shown: image::RgbaImage,
}

impl Pressed {
    /// Passed: the folder goes (a failing test leaves it, to look at).
    fn done(self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// [`press_then_close`] in a folder named after `name`, which must exit cleanly: None where
/// Xvfb or xdotool is missing.
fn press(name: &str, stage: &str, options: &str, before: &str, key: &str, after: &str) -> Option<Pressed> {
    if !common::has_xvfb() || !common::has_tools(&["xdotool", "timeout"], "apt-get install xdotool") {
        return None;
    }
    let dir = std::env::temp_dir().join(format!("raystages-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let (out, frames) = press_then_close(stage, options, before, key, after, &dir);
    assert_ran(&out, &frames, name);
    let shown = image::open(dir.join("shot.png")).expect("a screenshot").into_rgba8();
    Some(Pressed { dir, frames, shown })
}

/// Runs the stage's window with `options`, presses `key` once its frame log has a line
/// matching `before`, then Esc once the shell condition `after` holds over the log (`"$3"`),
/// and waits for it to close, saving its last frame: [`drive`]'s answer. The log's lines, not
/// their count, say when, since a loaded machine may present an extra frame for an expose.
fn press_then_close(
    stage: &str,
    options: &str,
    before: &str,
    key: &str,
    after: &str,
    dir: &std::path::Path,
) -> (std::process::Output, String) {
    let name = std::path::Path::new(stage)
        .file_name()
        .expect("a binary")
        .to_string_lossy();
    let script = format!(
        r#"
        "$1" {options} --frames 10000 --screenshot "$2" > "$3" &
        app=$!
        until grep -q "{before}" "$3"; do sleep 0.1; done
        win=$(xdotool search --name {name} | head -n 1)
        xdotool windowfocus --sync "$win"
        xdotool key {key}
        until {after}; do sleep 0.1; done
        xdotool key Escape
        wait "$app"
    "#
    );
    drive(&script, stage, dir)
}

/// That the window `what` ran and closed cleanly, or its exit, frame log and stderr.
fn assert_ran(out: &std::process::Output, frames: &str, what: &str) {
    assert!(
        out.status.success(),
        "{what} failed (exit {:?}); frames: {frames:?}; {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `script` under Xvfb, at most a minute, as `sh -c script sh STAGE SHOT LOG` with the
/// screenshot and the stage's frame log in `dir`: how it exited, and the log. One at a time: a
/// window's X server, its tracer and the keys it is sent do not share the machine's 2 cores with
/// another's (together they lost a key press or an expose's order about one run in 15).
fn drive(script: &str, stage: &str, dir: &std::path::Path) -> (std::process::Output, String) {
    static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let log = dir.join("frames.log");
    let out = Command::new("timeout")
        .args([
            "60",
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1024x768x24",
            "sh",
            "-c",
            script,
            "sh",
            stage,
        ])
        .arg(dir.join("shot.png"))
        .arg(&log)
        .env("XDG_RUNTIME_DIR", dir)
        .output()
        .expect("timeout runs");
    (out, std::fs::read_to_string(&log).unwrap_or_default())
}

/// `--watch`: a module changed on disk is traced in the window without a restart (the frame
/// after the change shows the last image while the new shader compiles, the next one the new
/// image); a module that no longer compiles is said in one line on stderr, with its module and
/// line, and nothing new is presented until it compiles again. The modules are a copy in a folder of the test's own
/// (`RAYSTAGES_SHADERS`), so the checkout's stay as they are.
#[test]
fn watch_traces_an_edited_module_and_keeps_the_image_on_a_mistake() {
    if !common::has_xvfb() || !common::has_tools(&["timeout", "sed"], "apt-get install coreutils sed") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-watch-{}", std::process::id()));
    let shaders = dir.join("shaders");
    std::fs::create_dir_all(&shaders).expect("make the test folder");
    for module in raystages::shader::ALL {
        std::fs::write(shaders.join(format!("{}.wgsl", module.name)), module.source).expect("copy a module");
    }
    let albedo = "return material(h.material).color;";
    assert!(
        raystages::shader::COLOR.source.contains(albedo),
        "color.wgsl is not as this test expects"
    );
    let script = format!(
        r#"
        s="{shaders}"
        export RAYSTAGES_SHADERS="$s"
        "$1" --width 160 --height 120 --watch --converge 1 --frames 5 --screenshot "$2" > "$3" 2> "$3.err" &
        app=$!
        until grep -q "frame 1 presented" "$3"; do sleep 0.1; done
        sed -i 's/{albedo}/return vec3f(1.0, 0.0, 0.0);/' "$s/color.wgsl"
        until grep -q "frame 3 presented" "$3"; do sleep 0.1; done
        cp "$s/shadow.wgsl" "$s/shadow.good"
        sed -i '0,/return/s//retrun/' "$s/shadow.wgsl"
        until grep -q "shadow.wgsl line" "$3.err"; do sleep 0.1; done
        sleep 0.5
        if grep -q "frame 4 presented" "$3"; then echo "a frame after the mistake" >&2; kill "$app"; exit 1; fi
        cp "$s/shadow.good" "$s/shadow.wgsl"
        wait "$app"
        cat "$3.err" >&2
    "#,
        shaders = shaders.display(),
        albedo = albedo.replace('[', "\\[").replace(']', "\\]")
    );
    let (out, frames) = drive(&script, env!("CARGO_BIN_EXE_stage4"), &dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_ran(&out, &frames, "the watched window");
    let error: Vec<&str> = stderr.lines().filter(|l| l.contains("shadow.wgsl line")).collect();
    assert_eq!(error.len(), 1, "one line for the mistake: {stderr}");
    assert!(error[0].starts_with("stage4: shadow.wgsl line "), "{}", error[0]);
    // The last frame is the edited colour, as the tracer renders those modules headless.
    let stage = &common::stages::stage4::STAGE;
    let mut tracer = common::tracer(stage, "lecture");
    let options = raystages::RenderOptions {
        width: 160,
        height: 120,
        ..raystages::RenderOptions::default()
    };
    let before = tracer.render(common::gpu(), &options).expect("renders").image;
    let texts = stage
        .modules
        .iter()
        .map(|m| std::fs::read_to_string(shaders.join(format!("{}.wgsl", m.name))).expect("a module"))
        .collect();
    tracer.set_texts(texts, &options).expect("the edited modules compile");
    let edited = tracer.render(common::gpu(), &options).expect("renders").image;
    assert_ne!(edited, before, "the edit changes the image");
    let shown = image::open(dir.join("shot.png")).expect("a screenshot").into_rgba8();
    assert_shows(&shown, &edited, "the window after the edits");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--exercise` in the window: a learner's file that does not compile is not checked, the
/// starting point fails the check in every setup's terms, and Y then shows the course's image of
/// the setup where it failed (the one the window writes beside the file), and H a hint; once
/// the answer is saved over it the window checks it again and it passes. The exercise folder is the test's
/// own (`RAYSTAGES_EXERCISE`).
#[test]
fn the_exercise_window_checks_each_save() {
    if !common::has_xvfb() || !common::has_tools(&["timeout", "xdotool"], "apt-get install coreutils xdotool") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-exercise-window-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("exercise")).expect("make the test folder");
    let exercise = raystages::exercise::find("shadow").expect("an exercise").exercise;
    let answer = dir.join("answer.wgsl");
    std::fs::write(&answer, exercise.answered()).expect("write the answer");
    let start = dir.join("start.wgsl");
    std::fs::write(&start, exercise.starting_point()).expect("write the starting point");
    let broken = exercise.answered().replacen("return", "retrun", 1);
    std::fs::write(dir.join("exercise/shadow.wgsl"), broken).expect("a file that does not compile");
    let script = format!(
        r#"
        export RAYSTAGES_EXERCISE="{dir}/exercise"
        "$1" --exercise shadow --frames 10000 --screenshot "$2" > "$3" 2> "$3.err" &
        app=$!
        until grep -q "frame 1 presented" "$3"; do sleep 0.1; done
        cp "{start}" "{dir}/exercise/shadow.wgsl"
        until grep -q "presented.*shadow: not yet" "$3"; do sleep 0.1; done
        win=$(xdotool search --name stage4 | head -n 1)
        xdotool windowfocus --sync "$win"
        xdotool key y
        # A frame presented after the flip was said: the converging samples present others.
        until sed -n '/showing the course/,$p' "$3" | grep -q presented; do sleep 0.1; done
        xdotool key h
        until grep -q "shadow hint 1 of" "$3"; do sleep 0.1; done
        xdotool key Escape
        wait "$app"
        cat "$3.err" >&2
    "#,
        dir = dir.display(),
        start = start.display()
    );
    let (out, frames) = drive(&script, env!("CARGO_BIN_EXE_stage4"), &dir);
    assert_ran(&out, &frames, "the exercise window");
    let first = frames
        .lines()
        .find(|l| l.contains("frame 1 presented"))
        .expect("a first frame");
    assert!(
        first.contains("not checked"),
        "a file that does not compile is not checked: {first}"
    );
    assert!(frames.contains("pixels differ"), "the starting point fails: {frames}");
    let course = image::open(dir.join("exercise/shadow-course.png"))
        .expect("the course's image, written beside the file")
        .into_rgba8();
    let shown = image::open(dir.join("shot.png")).expect("a screenshot").into_rgba8();
    assert_shows(&shown, &course, "Y, the course's image of the setup that failed");
    // The answer saved over it passes.
    let script = format!(
        r#"
        export RAYSTAGES_EXERCISE="{dir}/exercise"
        "$1" --exercise shadow --frames 10000 > "$3" 2> "$3.err" &
        app=$!
        until grep -q "presented.*shadow: not yet" "$3"; do sleep 0.1; done
        cp "{answer}" "{dir}/exercise/shadow.wgsl"
        until grep -q "presented.*shadow: passed" "$3"; do sleep 0.1; done
        kill "$app"
    "#,
        dir = dir.display(),
        answer = answer.display()
    );
    let (out, frames) = drive(&script, env!("CARGO_BIN_EXE_stage4"), &dir);
    assert_ran(&out, &frames, "the exercise window with the answer");
    assert!(frames.contains("the same as the course's in all"), "{frames}");
    let _ = std::fs::remove_dir_all(&dir);
}
