//! The house's rules, checked: the stage list in `stages/mod.rs` is the one that `Cargo.toml`,
//! the README's stage table and the guide follow; the stage binaries link none of the lab; and
//! no timing or commit hash stands outside the pages of `docs/` where measurements live
//! (`measurements.md`, `speed.md`, `accuracy.md`), and no commit hash in the README, whose
//! figures those pages name the runs of.

mod common;
#[path = "structure/shape.rs"]
mod shape;

use std::path::{Path, PathBuf};

use common::{RAY_STAGES, stages};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The `[[bin]]` targets of `Cargo.toml`, as (name, path).
fn binaries() -> Vec<(String, String)> {
    let manifest = read("Cargo.toml");
    let value = |block: &str, key: &str| {
        block.lines().find_map(|l| {
            l.strip_prefix(key)?
                .trim()
                .strip_prefix('=')
                .map(|v| v.trim().trim_matches('"').to_string())
        })
    };
    manifest
        .split("[[bin]]")
        .skip(1)
        .map(|block| {
            let block = block.split("\n[").next().unwrap_or(block);
            (
                value(block, "name").expect("a [[bin]] has a name"),
                value(block, "path").expect("a [[bin]] has a path"),
            )
        })
        .collect()
}

/// The stages' binaries, in the list's order, and the course runner (the browser course's `web` is
/// its own crate's).
#[test]
fn the_binaries_are_the_stage_list() {
    let mut expected: Vec<(String, String)> = stages::names()
        .into_iter()
        .map(|n| (n.to_string(), format!("stages/{n}.rs")))
        .collect();
    expected.push(("course".to_string(), "src/bin/course.rs".to_string()));
    assert_eq!(binaries(), expected, "Cargo.toml's [[bin]]s against stages/mod.rs");
}

/// The README's stage table: a row per stage in the list's order, each with the stage's book
/// program and its module-list change, which is computed here from the module lists.
#[test]
fn the_readme_table_follows_the_stage_list() {
    let readme = read("README.md");
    let rows: Vec<Vec<&str>> = readme
        .lines()
        .filter(|l| l.starts_with("| [") && l.contains("](docs/stage"))
        .map(|l| l.split('|').map(str::trim).collect())
        .collect();
    let names: Vec<String> = rows
        .iter()
        .map(|cells| {
            let n = cells[1].trim_start_matches('[').split(']').next().expect("[N]");
            format!("stage{n}")
        })
        .collect();
    assert_eq!(names, stages::names(), "the README's stage table");
    let mut before: &[raystages::shader::Module] = &[];
    for (stage, cells) in RAY_STAGES.iter().zip(&rows[1..]) {
        assert_eq!(
            cells[3].replace('–', "-"),
            stage.program,
            "{}'s book program",
            stage.name
        );
        let change = cells[4];
        let named = |m: &raystages::shader::Module| {
            change
                .split('`')
                .skip(1)
                .step_by(2)
                .flat_map(str::split_whitespace)
                .any(|w| w == m.name)
        };
        let removed = before.iter().filter(|m| !stage.modules.contains(m));
        let added = stage.modules.iter().filter(|m| !before.contains(m));
        for m in removed.chain(added) {
            assert!(named(m), "{}'s row does not name {} in {change:?}", stage.name, m.name);
        }
        before = stage.modules;
    }
}

/// One title per stage: the binary's (`STAGE.title`, the window's title and the page's), the
/// README's table, the guide's index and the stage's page say the same words.
#[test]
fn every_stage_has_one_title() {
    let readme = read("README.md");
    let guide = read("docs/README.md");
    let titles = std::iter::once(("stage1", raystages::add::TITLE)).chain(RAY_STAGES.iter().map(|s| (s.name, s.title)));
    for (name, title) in titles {
        let n = name.trim_start_matches("stage");
        let row = format!("| [{n}](docs/{name}.md) | {title} |");
        assert!(
            readme.contains(&row),
            "the README's row for {name} does not say {title:?}"
        );
        let entry = format!("[Stage {n}: {title}]({name}.md)");
        assert!(guide.contains(&entry), "the guide's index does not say {entry:?}");
        let page = read(&format!("docs/{name}.md"));
        let heading = format!("# Stage {n}: {title}");
        assert_eq!(page.lines().next(), Some(heading.as_str()), "docs/{name}.md's heading");
    }
}

#[test]
fn every_stage_has_a_guide_page() {
    let guide = read("docs/README.md");
    for name in stages::names() {
        let page = format!("{name}.md");
        assert!(root().join("docs").join(&page).is_file(), "docs/{page} is missing");
        assert!(
            guide.contains(&format!("]({page})")),
            "docs/README.md does not link {page}"
        );
    }
}

/// The stage binaries are this package's; the lab's dependencies are only the lab's (and so
/// reach the tests and the benches, never a stage).
#[test]
fn the_stages_link_none_of_the_lab() {
    let manifest = read("Cargo.toml");
    let dependencies = manifest
        .split("[dependencies]")
        .nth(1)
        .and_then(|rest| rest.split("\n[").next())
        .expect("Cargo.toml has [dependencies]");
    let lab = read("lab/Cargo.toml");
    for krate in ["nv-flip", "rayon"] {
        assert!(lab.contains(&format!("\n{krate} =")), "the lab depends on {krate}");
        assert!(
            !dependencies.contains(&format!("\n{krate} =")),
            "a stage binary would link {krate}"
        );
    }
    assert!(
        !dependencies.contains("raystages-lab"),
        "a stage binary would link the lab"
    );
}

/// Every tracked source and page but the pages that hold measurements.
fn sources() -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut folders: Vec<PathBuf> = ["src", "lab", "stages", "shaders", "tests", "benches", "web", "docs"]
        .iter()
        .map(|f| root().join(f))
        .collect();
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display())) {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "rs" || e == "wgsl" || e == "md") {
                files.push(path);
            }
        }
    }
    const MEASUREMENTS: [&str; 3] = ["docs/measurements.md", "docs/speed.md", "docs/accuracy.md"];
    files.retain(|p| !MEASUREMENTS.iter().any(|m| p.ends_with(m)));
    files.sort();
    files
}

/// A number of milliseconds ("94 ms", "2.5ms"), where the text around it says one.
fn timing(line: &str) -> Option<&str> {
    let bytes = line.as_bytes();
    line.match_indices("ms").find_map(|(at, _)| {
        let after = bytes.get(at + 2).copied();
        if after.is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_') {
            return None;
        }
        let before = line[..at].trim_end_matches(' ');
        before
            .as_bytes()
            .last()
            .is_some_and(u8::is_ascii_digit)
            .then(|| &line[at.saturating_sub(8)..(at + 2).min(line.len())])
    })
}

/// A word that looks like an abbreviated commit hash: 7 to 40 hex digits, with both a digit and
/// a letter, and no `0x` or `0b` in front; digits ending in `e` are a float's mantissa
/// (`1.1920929e-7`).
fn commit(line: &str) -> Option<&str> {
    line.split(|c: char| !c.is_ascii_alphanumeric()).find(|w| {
        (7..=40).contains(&w.len())
            && w.bytes().all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
            && w.bytes().any(|b| b.is_ascii_digit())
            && w.bytes().any(|b| b.is_ascii_lowercase())
            && !w.starts_with("0x")
            && !w.starts_with("0b")
            && !(w.ends_with('e') && w[..w.len() - 1].bytes().all(|b| b.is_ascii_digit()))
    })
}

#[test]
fn measurements_live_in_speed_md_and_the_readme() {
    // The finders themselves, on what they must and must not find.
    assert_eq!(timing("took 138 ms against"), Some("ook 138 ms"));
    assert_eq!(timing("{ms:.1} ms"), None);
    assert_eq!(timing("params"), None);
    assert!(commit("cargo bench --bench ab -- 86a5acf^ 86a5acf").is_some());
    assert!(commit("0b10000 and 0x7feb352d, 1073741824, defaced").is_none());
    assert!(commit("5.9604645e-8 and 1.1920929e-7").is_none());
    let mut found = Vec::new();
    for path in sources() {
        let text = std::fs::read_to_string(&path).expect("readable");
        for (n, line) in text.lines().enumerate() {
            if let Some(what) = timing(line).or_else(|| commit(line)) {
                let name = path.strip_prefix(root()).unwrap_or(&path).display().to_string();
                found.push(format!("{name}:{}: {what:?}", n + 1));
            }
        }
    }
    // This file's own examples above are the finders' test cases.
    found.retain(|f| !f.starts_with("tests/structure.rs"));
    // The README quotes figures, but names no commit: the pages in docs/ say which run gave each.
    for (n, line) in read("README.md").lines().enumerate() {
        if let Some(what) = commit(line) {
            found.push(format!("README.md:{}: {what:?}", n + 1));
        }
    }
    assert!(
        found.is_empty(),
        "measurements and their commits belong in docs/measurements.md, docs/speed.md or \
         docs/accuracy.md (the README may quote a figure, but names no commit):\n{}",
        found.join("\n")
    );
}

/// The exercises' sections of a guide page: every stage has at least two exercises, and its page
/// a heading for each, in the course's order, naming it and the command that opens it.
#[test]
fn every_guide_page_heads_its_exercises_in_order() {
    let mut stages: Vec<&str> = raystages::exercise::all().iter().map(|l| l.stage).collect();
    stages.dedup();
    assert_eq!(
        stages,
        stages::names(),
        "every stage has exercises, in the stage list's order"
    );
    for stage in stages {
        let lessons: Vec<_> = raystages::exercise::all()
            .into_iter()
            .filter(|l| l.stage == stage)
            .collect();
        assert!(
            lessons.len() >= 2,
            "{stage} has {} exercise(s), not two or more",
            lessons.len()
        );
        let page = read(&format!("docs/{stage}.md"));
        let mut last = 0;
        for (n, lesson) in lessons.iter().enumerate() {
            let e = lesson.exercise;
            let heading = format!("### Exercise {}: {} (`{}`)", n + 1, e.title, e.name);
            let at = page
                .find(&heading)
                .unwrap_or_else(|| panic!("docs/{stage}.md has no heading {heading:?}"));
            assert!(at > last, "docs/{stage}.md: {heading:?} is out of order");
            last = at;
            let command = format!("--bin {stage} -- --exercise {}", e.name);
            assert!(
                section(&page, at).contains(&command),
                "docs/{stage}.md: {} lacks {command:?}",
                e.name
            );
        }
    }
}

/// One exercise's section of a page, from its heading at `at` to the next heading.
fn section(page: &str, at: usize) -> &str {
    let rest = &page[at..];
    let end = ["\n## ", "\n### "]
        .iter()
        .filter_map(|h| rest[1..].find(h))
        .min()
        .map_or(rest.len(), |i| i + 1);
    &rest[..end]
}

/// The answer's lines that give it away: those of more than a few words, without comments.
fn answer_lines(text: &str) -> Vec<String> {
    text.lines()
        .map(str::trim)
        .filter(|l| l.len() >= 20 && !l.starts_with("//"))
        .map(str::to_string)
        .collect()
}

/// No guide page shows an exercise's answer before or outside its spoiler: each exercise's
/// section folds the course's functions into a `<details>` block ("show the course's answer"),
/// and none of the answer's lines appears anywhere else on the page.
#[test]
fn no_guide_page_shows_an_answer_outside_its_spoiler() {
    const OPEN: &str = "<details><summary>show the course's answer</summary>";
    for lesson in raystages::exercise::all() {
        let e = lesson.exercise;
        let path = format!("docs/{}.md", lesson.stage);
        let page = read(&path);
        let at = page
            .find(&format!("(`{}`)", e.name))
            .unwrap_or_else(|| panic!("{path} has no section for {}", e.name));
        let own = section(&page, at);
        let spoiler = own
            .split(OPEN)
            .nth(1)
            .and_then(|s| s.split("</details>").next())
            .unwrap_or_else(|| panic!("{path}: {}'s section has no {OPEN:?} block", e.name));
        // The page with every spoiler folded away.
        let folded: String = page
            .split(OPEN)
            .enumerate()
            .map(|(i, part)| {
                if i == 0 {
                    part
                } else {
                    part.split_once("</details>").map_or("", |(_, after)| after)
                }
            })
            .collect();
        for function in e.functions() {
            let answer = raystages::exercise::function_text(e.answer().source, function)
                .unwrap_or_else(|| panic!("{}.wgsl has no fn {function}", e.module));
            for line in answer_lines(&answer) {
                assert!(spoiler.contains(&line), "{path}: {}'s spoiler lacks {line:?}", e.name);
                assert!(
                    !folded.contains(&line),
                    "{path} shows {:?} of {}'s answer outside its spoiler",
                    line,
                    e.name
                );
            }
        }
    }
}

/// The guide's index lists the course's path: each stage's exercises, by name and title, in
/// the course's order, so that it cannot drift from the stage files.
#[test]
fn the_guides_index_lists_the_course_in_order() {
    let index = read("docs/README.md");
    let rows: Vec<&str> = index.lines().filter(|l| l.starts_with("| [")).collect();
    let mut stages: Vec<&str> = raystages::exercise::all().iter().map(|l| l.stage).collect();
    stages.dedup();
    assert_eq!(rows.len(), stages.len(), "docs/README.md's table has a row per stage");
    for (row, stage) in rows.iter().zip(stages) {
        let listed: Vec<String> = raystages::exercise::all()
            .iter()
            .filter(|l| l.stage == stage)
            .map(|l| format!("`{}` {}", l.exercise.name, l.exercise.title))
            .collect();
        let n = stage.trim_start_matches("stage");
        assert_eq!(
            *row,
            format!("| [{n}]({stage}.md) | {} |", listed.join("; ")),
            "docs/README.md"
        );
    }
}

/// The functions of the lecture, by module. Each reads as the lecture's, top to bottom: the robust
/// method's twin of one is `<name>_robust`, beside it, and the switch between them is one line.
const LECTURE_FUNCTIONS: &[(&str, &[&str])] = &[
    ("camera", &["primary_ray"]),
    ("sphere", &["sphere_t", "hit_sphere"]),
    ("box", &["slab_t", "slab_hit", "slab_point", "slab_normal", "box_uv"]),
    ("aligned", &["hit_box"]),
    ("oriented", &["hit_box"]),
    ("plane", &["hit_plane"]),
    ("room", &["hit_room", "room_uv"]),
    ("world", &["closest_hit"]),
    ("world_room", &["closest_hit"]),
    ("color", &["albedo"]),
    ("texture", &["albedo", "texel"]),
    ("flat", &["shade"]),
    ("phong", &["lighting"]),
    ("lit", &["shade"]),
    ("unlit", &["shade", "lit"]),
    ("unshadowed", &["light_visible"]),
    ("shadow", &["light_visible"]),
    ("ray", &["offset_origin"]),
    ("trace", &["raytrace"]),
    ("reflect", &["raytrace"]),
    ("refract", &["raytrace", "bend"]),
    ("stack", &["raytrace", "children", "worth_tracing"]),
];

/// The names of a WGSL signature's parameters: `fn f(r: Ray, inside: ptr<function, bool>)` has
/// `r` and `inside`, each the last word before a colon.
fn parameters(signature: &str) -> Vec<&str> {
    let list = signature.split_once('(').map_or("", |(_, rest)| rest);
    let list = list.rsplit_once(')').map_or(list, |(inside, _)| inside);
    let parts: Vec<&str> = list.split(':').collect();
    parts[..parts.len() - 1]
        .iter()
        .filter_map(|part| part.rsplit([' ', ',', '(']).find(|w| !w.is_empty()))
        .collect()
}

/// `if ROBUST { return f_robust(a, b); }` or `if ROBUST { f_robust(a, b); return; }`, where
/// `f_robust` is `name`'s twin, given some of `name`'s own parameters, in order.
fn is_switch(line: &str, name: &str, params: &[&str]) -> bool {
    let call = line
        .strip_prefix("if ROBUST { return ")
        .and_then(|rest| rest.strip_suffix("; }"))
        .or_else(|| {
            line.strip_prefix("if ROBUST { ")
                .and_then(|rest| rest.strip_suffix("; return; }"))
        });
    let Some(args) = call
        .and_then(|c| c.strip_prefix(&format!("{name}_robust(")))
        .and_then(|c| c.strip_suffix(')'))
    else {
        return false;
    };
    let mut rest = params.iter();
    args.split(", ").all(|a| rest.any(|p| p == &a))
}

/// No function of the lecture interleaves the robust method's lines with its own: none tests
/// `ROBUST` (no `if ROBUST`, `!ROBUST` or `select(.., ROBUST)`) but in the one-line switch to its
/// twin, first in the function, and the twin is in the same module.
#[test]
fn the_lectures_functions_read_unbroken() {
    let mut broken = Vec::new();
    for (module, names) in LECTURE_FUNCTIONS {
        let source = raystages::shader::ALL
            .iter()
            .find(|m| m.name == *module)
            .unwrap_or_else(|| panic!("no module {module}"))
            .source;
        for name in *names {
            let Some(text) = raystages::exercise::function_text(source, name) else {
                broken.push(format!("{module}.wgsl has no fn {name}"));
                continue;
            };
            let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
            let params = parameters(lines.next().expect("a signature"));
            for (i, line) in lines.enumerate().filter(|(_, l)| l.contains("ROBUST")) {
                let twin = format!("{name}_robust");
                if i != 0 || !is_switch(line, name, &params) {
                    broken.push(format!("{module}.wgsl, {name}: {line:?}"));
                } else if raystages::exercise::function_text(source, &twin).is_none() {
                    broken.push(format!("{module}.wgsl, {name}: no fn {twin} beside it"));
                }
            }
        }
    }
    assert!(
        broken.is_empty(),
        "the robust method breaks into the lecture's functions:\n{}",
        broken.join("\n")
    );
}
