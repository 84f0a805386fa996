//! The exercises on the page: the check, its where-line and hints, stage 1's sums, and every
//! course answer passing.

use super::*;

/// An image the page hands over as base64 RGBA, `size` x `size`.
fn square(page: &Page, js: &str, size: u32) -> image::RgbaImage {
    image::RgbaImage::from_raw(size, size, page.bytes(js)).unwrap_or_else(|| panic!("{js}: not {size} x {size} RGBA"))
}

/// The line of the page's check of `text`, once it is checked.
fn verdict_of(page: &Page, text: &str) -> String {
    let json = serde_json::to_string(text).expect("JSON");
    page.wait_until(&format!("raystages.exercise.verdict()?.text === {json}"), "the check");
    let line = page.eval("raystages.exercise.verdict().line");
    line.as_str().expect("a line").to_string()
}

/// The exercise on the page, stage 4's shadow ray: the page's guard is the judge's; the check
/// traces each setup as the binary does (the lecture's setup is the page's own image, the
/// others lavapipe's renders); a known wrong answer's line is the Rust Verdict's, word for
/// word, naming the objects; the flip button and Y show the course's image and yours; a hint
/// comes on demand; a loop that never ends is said so; the answer passes and links to the next
/// exercise; a reload keeps the text, the hints and the pass, which the index's card shows.
#[test]
fn the_exercise_checks_on_the_page() {
    use raystages::exercise::judge::{CLOSENESS, Judge, Outcome, Verdict};
    use raystages::exercise::{Checked, guard, where_line};
    let Some((_one, session)) = session() else { return };
    let started = Instant::now();
    let lesson = raystages::exercise::find("shadow").expect("an exercise");
    let exercise = lesson.exercise;
    let stage4 = stage("stage4");
    let Checked::Images(setups) = exercise.checked else {
        panic!("shadow checks images")
    };
    let path = "stage4.html?exercise=shadow";
    // Nothing kept from an earlier run.
    Page::open(&session, "index.html").eval("localStorage.clear()");
    let page = Page::open(&session, path);
    assert_eq!(
        page.eval("raystages.check().passes"),
        true,
        "the course's modules: {}",
        page.eval("raystages.check().line")
    );

    // The page's loop guard is the judge's.
    let stack = raystages::exercise::find("stack")
        .expect("stage 10's exercise")
        .exercise;
    let texts = [
        exercise.starting_point(),
        stack.answered(),
        "fn f() {\n    loop {\n        for (var i = 0u; i < 3u; i += 1u) { while (a) { x(); } }\n    }\n    // a loop { in a comment\n    while(b){}\n    let floor = 1; let looped = 2;\n}\nfn g() { loop{} }\n// ünïcödé\nfn h_é() { let ß = 1; while(ß > 0) { } }".to_string(),
    ];
    for (text, limit) in texts.iter().zip([72, 5000, 7]) {
        let json = serde_json::to_string(text).expect("JSON");
        let js = page.eval(&format!("raystages.exercise.guarded({json}, {limit})"));
        assert_eq!(
            js.as_str(),
            Some(guard::guarded(text, limit).as_str()),
            "the guard of {text}"
        );
    }

    // The course's image of each setup: the lecture's is the page's own, and every one is
    // lavapipe's render of the setup within stage 4's SwiftShader tolerance (exact).
    let first = page.image();
    let (_, pixels, channel) = swiftshader_tolerance("stage4");
    for (i, setup) in setups.iter().enumerate() {
        let course = square(&page, &format!("raystages.exercise.course({i})"), setup.size);
        if i == 0 {
            assert!(course == first, "the check's lecture view is not the page's image");
        }
        let traced = setup.stage(stage4).expect("a stage");
        let (scene, layers, options) = setup.load(traced).expect("the setup loads");
        let expected = common::render_scene(traced, scene, &layers, &options);
        let d = raystages_lab::compare::compare(&expected, &course);
        let off = pixels_off(&expected, &course);
        assert!(
            off <= pixels && d.max_channel <= channel,
            "{}: the page's course image is {off} pixels and {} off lavapipe's",
            setup.name,
            d.max_channel
        );
    }

    // Started, the starting point is checked, and fails.
    page.eval("document.getElementById('exercise-start').click()");
    let line = verdict_of(&page, &exercise.starting_point());
    assert!(line.starts_with("not yet: "), "{line}");
    // D still shows where the page's image differs from the snapshot.
    page.idle();
    assert_eq!(
        page.eval("raystages.check().passes"),
        false,
        "the starting point matches the snapshot"
    );
    page.key("d");
    assert_eq!(
        page.eval("raystages.check().difference"),
        true,
        "D shows the difference view"
    );
    page.key("d");

    // A known wrong answer, no shadow: the line is the Rust one's for the page's images, and
    // the judge's on lavapipe, word for word.
    let answered = exercise.answered();
    let lit = "return blocker.object < 0 || blocker.t >= length(to_light);";
    assert!(answered.contains(lit), "shadow.wgsl is not as this test expects");
    let no_shadow = answered.replacen(lit, "return true;", 1);
    let checking = Instant::now();
    page.edit("shadow", &no_shadow);
    let line = verdict_of(&page, &no_shadow);
    println!(
        "the page's check of a wrong answer took {:.1} s: {line}",
        checking.elapsed().as_secs_f64()
    );
    let setup = &setups[0];
    let (scene, _, _) = setup.load(stage4).expect("the setup loads");
    let [yours, course, objects] =
        ["yours", "course", "objects"].map(|w| square(&page, &format!("raystages.exercise.image('{w}')"), setup.size));
    let w = where_line::compare(setup.name, &scene, &course, &yours, &objects, CLOSENESS).expect("they differ");
    assert_eq!(line, format!("not yet: {w}"), "the page's where-line");
    assert!(
        !w.objects.is_empty() && w.objects.iter().all(|(name, _)| name != "the background"),
        "{line}"
    );
    let mut judge = Judge::new(common::gpu());
    let judged = judge.check(&lesson, &no_shadow).expect("the judge checks");
    assert_eq!(
        line,
        judged.to_string(),
        "the page's line against the judge's on lavapipe"
    );

    // The flip button shows the course's image of the setup, and Y yours again.
    let shown = |page: &Page| square(page, "raystages.exercise.shownImage()", setup.size);
    assert!(shown(&page) == yours, "the check does not show your image first");
    page.eval("document.getElementById('exercise-flip').click()");
    assert!(
        shown(&page) == course,
        "the flip button did not show the course's image"
    );
    assert_eq!(page.eval("raystages.exercise.verdict().shown"), "course");
    page.key("y");
    assert!(shown(&page) == yours, "Y did not show yours again");

    // A hint, on demand, and the next with H.
    let hints = exercise.hints();
    let shown_hints = "JSON.stringify([...document.querySelectorAll('#hints p')].map((p) => p.textContent))";
    assert_eq!(page.eval(shown_hints), "[]");
    page.eval("document.getElementById('exercise-hint').click()");
    let said = |n: usize| {
        (0..n)
            .map(|i| format!("hint {} of {}: {}", i + 1, hints.len(), hints[i]))
            .collect::<Vec<_>>()
    };
    assert_eq!(page.eval(shown_hints), serde_json::to_string(&said(1)).expect("JSON"));
    page.key("h");
    let seen = hints.len().min(2);
    assert_eq!(
        page.eval(shown_hints),
        serde_json::to_string(&said(seen)).expect("JSON")
    );

    // A loop that never ends is said as the judge says it.
    let endless = answered.replacen("let blocker", "loop { }\n    let blocker", 1);
    page.edit("shadow", &endless);
    let never = Verdict {
        exercise: exercise.name,
        outcome: Outcome::LoopNeverEnds { setup: setups[0].name },
        matched: Vec::new(),
        first: None,
    };
    assert_eq!(verdict_of(&page, &endless), never.to_string());
    // The live view traces it guarded too, and says the loop was stopped.
    page.wait_until(
        "document.getElementById('status').textContent.includes('a loop ran past its limit')",
        "the live view of the endless loop",
    );

    // The same image from another ray tree is said as the judge says it.
    let extra = answered.replacen("let blocker", "rays_traced += 1u;\n    let blocker", 1);
    page.edit("shadow", &extra);
    let line = verdict_of(&page, &extra);
    assert_eq!(
        line,
        judge.check(&lesson, &extra).expect("the judge checks").to_string()
    );
    assert!(line.contains("your ray tree is not"), "{line}");

    // The answer passes, and links to the next exercise of the course.
    page.edit("shadow", &answered);
    let names: Vec<&str> = setups.iter().map(|s| s.name).collect();
    let passed = format!(
        "passed: the same as the course's in all {} setups ({})",
        names.len(),
        names.join(", ")
    );
    assert_eq!(verdict_of(&page, &answered), passed);
    let all = raystages::exercise::all();
    let at = all
        .iter()
        .position(|l| l.exercise.name == exercise.name)
        .expect("in the course");
    let next = all[at + 1];
    page.wait_until(
        "!document.getElementById('exercise-next').hidden",
        "the link to the next exercise",
    );
    assert_eq!(
        page.eval("document.querySelector('#exercise-next a').getAttribute('href')"),
        format!("{}.html?exercise={}", next.stage, next.exercise.name)
    );
    page.assert_console_clean(path);
    drop(page);

    // A reload keeps the text and the hints seen; the index's card shows the pass, and
    // continues from the first exercise not passed.
    let page = Page::open(&session, path);
    assert_eq!(
        page.module_text("shadow"),
        answered,
        "the reload lost the learner's text"
    );
    let note = "document.getElementById('exercise-note').textContent";
    assert_eq!(page.eval(note), "", "the answer written in is not the course's");
    assert_eq!(
        page.eval(shown_hints),
        serde_json::to_string(&said(seen)).expect("JSON")
    );
    drop(page);
    let index = Page::open(&session, "index.html");
    let progress = |name: &str| {
        index.eval(&format!(
            "document.querySelector('li[data-exercise={name}] .progress').textContent"
        ))
    };
    assert_eq!(progress("shadow"), "passed");
    assert_eq!(progress(next.exercise.name), "not started");
    let first_open = all
        .iter()
        .find(|l| l.exercise.name != exercise.name)
        .expect("another exercise");
    assert_eq!(
        index.eval("document.querySelector('#continue a').getAttribute('href')"),
        format!("{}.html?exercise={}", first_open.stage, first_open.exercise.name)
    );
    index.assert_console_clean("index.html");
    // A text kept from before the course changed the code around the function is told apart,
    // and one kept under the key of before the exercises had names is still the learner's.
    let json = serde_json::to_string(&answered).expect("JSON");
    index.eval(&format!(
        "localStorage.removeItem('raystages text shadow'); \
         localStorage.setItem('raystages stage4 shadow', {json} + '\\n// a line the course no longer has\\n')"
    ));
    drop(index);
    let page = Page::open(&session, path);
    let said = page.eval(note);
    assert!(
        said.as_str().is_some_and(|s| s.contains("not the course's now")),
        "{said}"
    );
    assert_eq!(
        page.eval("localStorage.getItem('raystages stage4 shadow')"),
        serde_json::Value::Null,
        "the old key's text moved to its exercise's key"
    );

    // The course's module brought back: the text is forgotten, and the exercise not started.
    page.eval("document.getElementById('exercise-restore').click()");
    assert_eq!(
        page.module_text("shadow"),
        raystages::shader::SHADOW.source,
        "brought back"
    );
    assert_eq!(page.eval("raystages.exercise.status()"), "not_started");
    assert_eq!(
        page.eval("localStorage.getItem('raystages text shadow')"),
        serde_json::Value::Null
    );
    page.eval("localStorage.clear()");
    drop(page);
    println!("the exercise test took {:.1} s", started.elapsed().as_secs_f64());
}

/// Stage 1's exercises on its page, in a menu: the grid exercise's starting point fails where
/// the seeded pairs need a second row of workgroups, said word for word as the judge says it on
/// lavapipe (the page makes the same seeded arrays), and the answer passes as the judge's does.
#[test]
fn stage1_exercises_check_on_the_page() {
    use raystages::exercise::judge::Judge;
    let Some((_one, session)) = session() else { return };
    let started = Instant::now();
    Page::open(&session, "index.html").eval("localStorage.clear()");
    let lesson = raystages::exercise::find("grid").expect("stage 1's exercise");
    let exercise = lesson.exercise;
    let page = Page::open(&session, "stage1.html?exercise=grid");
    assert_eq!(
        page.eval("document.getElementById('exercise-menu').options.length"),
        common::stages::stage1::EXERCISES.len()
    );
    let mut judge = Judge::new(common::gpu());
    page.eval("document.getElementById('exercise-start').click()");
    let start = exercise.starting_point();
    let line = verdict_of(&page, &start);
    assert_eq!(line, judge.check(&lesson, &start).expect("checks").to_string());
    assert!(line.contains("sums differ"), "{line}");
    let answered = exercise.answered();
    page.edit("add", &answered);
    let line = verdict_of(&page, &answered);
    assert_eq!(line, judge.check(&lesson, &answered).expect("checks").to_string());
    assert!(line.starts_with("passed: "), "{line}");
    page.assert_console_clean("stage1.html?exercise=grid");
    page.eval("localStorage.clear()");
    println!("stage 1's exercise test took {:.1} s", started.elapsed().as_secs_f64());
}

/// Every exercise's answer passes the page's check, in every setup, on SwiftShader: the
/// course's module, its loops guarded, traces the course's images on another compiler too.
/// Long (every stage's setups, twice each): `cargo test --release -p raystages-web --test
/// browser every_answer -- --ignored --nocapture`.
#[test]
#[ignore = "long: traces every setup of every exercise in the browser"]
fn every_answer_passes_on_the_page() {
    let Some((_one, session)) = session() else { return };
    let mut failed = Vec::new();
    for lesson in raystages::exercise::all() {
        let exercise = lesson.exercise;
        let started = Instant::now();
        let json = serde_json::to_string(&exercise.answered()).expect("JSON");
        let index = Page::open(&session, "index.html");
        index.eval(&format!(
            "localStorage.clear(); localStorage.setItem('raystages text {}', {json})",
            exercise.name
        ));
        drop(index);
        let page = Page::open(&session, &format!("{}.html?exercise={}", lesson.stage, exercise.name));
        let line = verdict_of(&page, &exercise.answered());
        println!("{} ({:.1} s): {line}", exercise.name, started.elapsed().as_secs_f64());
        if !line.starts_with("passed: ") {
            failed.push(format!("{}: {line}", exercise.name));
        }
        page.eval("localStorage.clear()");
    }
    assert!(
        failed.is_empty(),
        "answers that fail on the page:\n{}",
        failed.join("\n")
    );
}
