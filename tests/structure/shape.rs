//! The house's shape: no module of `src/` reaches back to one that reaches it, no file passes
//! its size, and no struct holds more than fifteen fields.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::root;

/// Every file under `dir` (relative to the root) whose name ends with `ext`.
fn files(dir: &str, ext: &str) -> Vec<PathBuf> {
    fn walk(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                walk(&path, ext, out);
            } else if path.to_string_lossy().ends_with(ext) {
                out.push(path);
            }
        }
    }
    let mut out = Vec::new();
    if root().join(dir).is_dir() {
        walk(&root().join(dir), ext, &mut out);
    }
    out.sort();
    out
}

/// The text without comments and without its unit tests, which may reach anywhere.
fn code(text: &str) -> String {
    let text = text.split("#[cfg(test)]\nmod tests").next().unwrap_or(text);
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The module path of a file of `src/`: `window::state` for `src/window/state.rs`, `window` for
/// `src/window/mod.rs`, `` for `src/lib.rs`; None for the binaries.
fn module_of(path: &Path) -> Option<Vec<String>> {
    let relative = path.strip_prefix(root().join("src")).ok()?.with_extension("");
    let mut parts: Vec<String> = relative.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    if parts.first().is_some_and(|p| p == "bin") {
        return None;
    }
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    Some(parts)
}

/// The `crate::`, `super::` and `self::` paths in `code`, braces expanded one level.
fn paths(code: &str) -> Vec<Vec<String>> {
    let bytes = code.as_bytes();
    let in_path = |c: u8| c.is_ascii_alphanumeric() || c == b'_' || c == b':';
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = ["crate::", "super::", "self::"]
            .iter()
            .any(|p| bytes[i..].starts_with(p.as_bytes()));
        if !starts || (i > 0 && in_path(bytes[i - 1])) {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < bytes.len() && in_path(bytes[j]) {
            j += 1;
        }
        let mut text = code[i..j].to_string();
        if bytes.get(j) == Some(&b'{') {
            let close = code[j..].find('}').map_or(code.len(), |c| j + c);
            text.push_str(&code[j..close]);
            j = close;
        }
        match text.split_once('{') {
            Some((prefix, inner)) => {
                for item in inner.split(',') {
                    let item = item.split(" as ").next().unwrap_or("").trim();
                    let item = item.split("::{").next().unwrap_or(item);
                    if !item.is_empty() {
                        out.push(split(&format!("{prefix}{item}")));
                    }
                }
            }
            None => out.push(split(&text)),
        }
        i = j.max(i + 1);
    }
    out
}

fn split(path: &str) -> Vec<String> {
    path.split("::").filter(|s| !s.is_empty()).map(str::to_string).collect()
}

/// The module a path names, from module `at`: its longest prefix that is a module of `modules`.
fn target(at: &[String], path: &[String], modules: &BTreeSet<Vec<String>>) -> Option<Vec<String>> {
    let (mut base, mut rest) = match path.first().map(String::as_str) {
        Some("crate") => (Vec::new(), &path[1..]),
        Some("self") => (at.to_vec(), &path[1..]),
        Some("super") => (at.to_vec(), path),
        _ => return None,
    };
    while rest.first().is_some_and(|s| s == "super") {
        base.pop();
        rest = &rest[1..];
    }
    (0..=rest.len())
        .rev()
        .map(|n| [base.clone(), rest[..n].to_vec()].concat())
        .find(|m| modules.contains(m))
}

#[test]
fn no_import_circle_in_src() {
    let sources: Vec<(Vec<String>, String)> = files("src", ".rs")
        .into_iter()
        .filter_map(|p| Some((module_of(&p)?, code(&std::fs::read_to_string(&p).ok()?))))
        .collect();
    let modules: BTreeSet<Vec<String>> = sources.iter().map(|(m, _)| m.clone()).collect();
    // A module reaches the modules its paths name; a module's own children and the crate's root
    // (which declares every module) are not reaching back.
    let mut reaches: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for (module, text) in &sources {
        let targets = paths(text)
            .iter()
            .filter_map(|p| target(module, p, &modules))
            .filter(|t| !t.is_empty() && !t.starts_with(module))
            .collect();
        reaches.insert(module.clone(), targets);
    }
    let mut circles = Vec::new();
    for (from, targets) in &reaches {
        for to in targets {
            // A circle: `to` reaches back to `from`, directly or through others.
            let mut seen = BTreeSet::new();
            let mut next = vec![to.clone()];
            while let Some(m) = next.pop() {
                if !seen.insert(m.clone()) {
                    continue;
                }
                next.extend(reaches.get(&m).into_iter().flatten().cloned());
            }
            if seen.contains(from) {
                circles.push(format!("{} -> {}", from.join("::"), to.join("::")));
            }
        }
    }
    assert!(
        circles.is_empty(),
        "modules that reach back to themselves: {circles:#?}"
    );
}

#[test]
fn no_file_passes_its_size() {
    let limits = [
        ("src", ".rs", 400),
        ("lab/src", ".rs", 400),
        ("web/src", ".rs", 400),
        ("tests", ".rs", 600),
        ("lab/tests", ".rs", 600),
        ("web/tests", ".rs", 600),
        ("web/pages", ".js", 300),
    ];
    let mut over = Vec::new();
    for (dir, ext, most) in limits {
        for path in files(dir, ext) {
            let lines = std::fs::read_to_string(&path).expect("a source").lines().count();
            if lines > most {
                over.push(format!("{}: {lines} lines, over {most}", path.display()));
            }
        }
    }
    assert!(over.is_empty(), "files over their size: {over:#?}");
}

#[test]
fn no_struct_holds_more_than_fifteen_fields() {
    let mut over = Vec::new();
    for dir in ["src", "lab/src", "web/src"] {
        for path in files(dir, ".rs") {
            let text = code(&std::fs::read_to_string(&path).expect("a source"));
            for (at, _) in text.match_indices("struct ") {
                let rest = &text[at..];
                let Some(open) = rest.find(['{', ';', '(']) else {
                    continue;
                };
                if !rest[open..].starts_with('{') {
                    continue;
                }
                let body = &rest[open + 1..rest[open..].find('}').map_or(rest.len(), |c| open + c)];
                let fields = body
                    .lines()
                    .filter(|l| l.trim_end().ends_with(',') && l.contains(':'))
                    .count();
                if fields > 15 {
                    let name = rest[7..open].trim();
                    over.push(format!("{} {name}: {fields} fields", path.display()));
                }
            }
        }
    }
    assert!(over.is_empty(), "structs over fifteen fields: {over:#?}");
}
