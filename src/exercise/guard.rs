//! The check's loop guard: a learner's loop that never ends would hang the trace (a driver may
//! run it for half a minute, or assume it away), so each loop of the text being checked counts
//! its own turns, and past a limit it breaks and the pixel's ray count says so.

/// A pixel whose ray count is this or more ran a loop past its limit.
pub const OVERRUN: u32 = 1 << 30;

/// `text` with each `loop`, `for` and `while` given a counter of its own, declared just before
/// it (`var loop_turns_N = 0u;`) and counted first in its body, which breaks past `limit` turns
/// of that loop; all on the lines they were on, so that naga's line numbers stay the learner's.
pub fn guarded(text: &str, limit: u32) -> String {
    let mut out = String::with_capacity(text.len() + 400);
    let bytes = text.as_bytes();
    let mut i = 0;
    // The loop whose body's `{` is next (after a header's parentheses), and how many so far.
    let mut opening = None;
    let mut loops = 0;
    let mut depth = 0usize;
    while i < bytes.len() {
        let c = bytes[i];
        if text[i..].starts_with("//") {
            let end = text[i..].find('\n').map_or(text.len(), |n| i + n);
            out.push_str(&text[i..end]);
            i = end;
            continue;
        }
        if !c.is_ascii() {
            // Code only in ASCII matters here; a letter of another script is copied whole.
            let ch = text[i..].chars().next().expect("a char at a char boundary");
            out.push(ch);
            i += ch.len_utf8();
            continue;
        }
        let starts_word = i == 0 || !is_ident(bytes[i - 1]);
        if starts_word
            && opening.is_none()
            && let Some(word) = ["loop", "for", "while"]
                .into_iter()
                .find(|w| text[i..].starts_with(w) && bytes.get(i + w.len()).is_none_or(|&b| !is_ident(b)))
        {
            out.push_str(&format!("var loop_turns_{loops} = 0u; {word}"));
            i += word.len();
            opening = Some(loops);
            loops += 1;
            depth = 0;
            continue;
        }
        out.push(c as char);
        if let Some(n) = opening {
            match c {
                b'(' => depth += 1,
                b')' => depth = depth.saturating_sub(1),
                b'{' if depth == 0 => {
                    out.push_str(&format!(
                        " loop_turns_{n} += 1u; if loop_turns_{n} > {limit}u {{ rays_traced = {OVERRUN}u; break; }}"
                    ));
                    opening = None;
                }
                _ => {}
            }
        }
        i += 1;
    }
    out
}

/// The turns a right answer's loop may take in one run of it: twice the nodes of the fullest
/// ray tree of `depth` levels whose hits send at most `branching` rays each, and a few more.
pub fn limit(branching: u32, depth: u32) -> u32 {
    let nodes: u64 = (0..depth.min(24)).map(|k| u64::from(branching.max(1)).pow(k)).sum();
    (2 * nodes.min(1 << 16) + 16) as u32
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_loop_counts_its_own_turns_and_no_line_moves() {
        let text = "fn f() {\n    /* × */ loop {\n        for (var i = 0u; i < 3u; i += 1u) { x(); }\n    }\n    // a loop { in a comment\n    while (a) {\n    }\n    let floor = 1; let looped = 2;\n}\n";
        let out = guarded(text, 7);
        for n in 0..3 {
            assert_eq!(out.matches(&format!("var loop_turns_{n} = 0u; ")).count(), 1, "{out}");
            assert!(
                out.contains(&format!(
                    "loop_turns_{n} += 1u; if loop_turns_{n} > 7u {{ rays_traced = {OVERRUN}u; break; }}"
                )),
                "{out}"
            );
        }
        assert!(
            out.contains("var loop_turns_1 = 0u; for (var i = 0u; i < 3u; i += 1u) { loop_turns_1 += 1u;"),
            "{out}"
        );
        assert!(out.contains("// a loop { in a comment\n"));
        assert!(out.contains("let floor = 1; let looped = 2;"));
        assert_eq!(out.lines().count(), text.lines().count());
    }

    #[test]
    fn the_limit_follows_the_tree() {
        // Stage 10's `combined`: two children a hit, depth 4, at most 15 nodes.
        assert_eq!(limit(2, 4), 46);
        // One ray a pixel, with no bounce.
        assert_eq!(limit(0, 1), 18);
        assert_eq!(limit(1, 14), 44);
    }
}
