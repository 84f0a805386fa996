//! The check's loop guard: a learner's loop that never ends would hang the trace (a driver may
//! run it for half a minute, or assume it away), so each loop of the text being checked counts
//! its turns, and past a limit every loop breaks and the pixel's ray count says so.

/// A pixel whose ray count is this or more ran a loop past its limit.
pub const OVERRUN: u32 = 1 << 30;

/// `text` with `if loop_guard() { break; }` first in every `loop`, `for` and `while` body, on
/// the line the body opens on (so that naga's line numbers stay the learner's), and the guard
/// itself appended: at most `limit` turns of all its loops for each pixel.
pub fn guarded(text: &str, limit: u32) -> String {
    let mut out = String::with_capacity(text.len() + 400);
    let bytes = text.as_bytes();
    let mut i = 0;
    // Whether a loop keyword was seen and its body's `{` is next (after a header's parentheses).
    let mut opening = false;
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
            && !opening
            && let Some(word) = ["loop", "for", "while"]
                .into_iter()
                .find(|w| text[i..].starts_with(w) && bytes.get(i + w.len()).is_none_or(|&b| !is_ident(b)))
        {
            out.push_str(word);
            i += word.len();
            opening = true;
            depth = 0;
            continue;
        }
        out.push(c as char);
        if opening {
            match c {
                b'(' => depth += 1,
                b')' => depth = depth.saturating_sub(1),
                b'{' if depth == 0 => {
                    out.push_str(" if loop_guard() { break; }");
                    opening = false;
                }
                _ => {}
            }
        }
        i += 1;
    }
    out.push_str(&format!(
        "\n// The check's loop guard (not yours): past {limit} turns, every loop breaks.\n\
         var<private> loop_turns: u32 = 0u;\n\
         fn loop_guard() -> bool {{\n    loop_turns += 1u;\n    if loop_turns > {limit}u {{\n        rays_traced = {OVERRUN}u;\n        return true;\n    }}\n    return false;\n}}\n"
    ));
    out
}

/// The turns a right answer's loops may take for one invocation, which traces up to
/// `MAX_ROWS_PER_INVOCATION` pixels: for each, twice the nodes of the fullest ray tree of
/// `depth` levels whose hits send at most `branching` rays each, and a few more.
pub fn limit(branching: u32, depth: u32) -> u32 {
    let nodes: u64 = (0..depth.min(24)).map(|k| u64::from(branching.max(1)).pow(k)).sum();
    (2 * nodes.min(1 << 16) + 16) as u32 * crate::generated::MAX_ROWS_PER_INVOCATION
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_loop_body_gets_the_guard_and_no_line_moves() {
        let text = "fn f() {\n    /* × */ loop {\n        for (var i = 0u; i < 3u; i += 1u) { x(); }\n    }\n    // a loop { in a comment\n    while (a) {\n    }\n    let floor = 1; let looped = 2;\n}\n";
        let out = guarded(text, 7);
        assert_eq!(out.matches("if loop_guard() { break; }").count(), 3, "{out}");
        assert!(out.contains("// a loop { in a comment\n"));
        assert!(out.contains("let floor = 1; let looped = 2;"));
        let body = out.split("\n// The check's loop guard").next().unwrap();
        assert_eq!(body.lines().count(), text.lines().count());
        assert!(out.contains("loop_turns > 7u"));
    }

    #[test]
    fn the_limit_follows_the_tree() {
        // Stage 10's `combined`: two children a hit, depth 4, at most 15 nodes.
        let rows = crate::generated::MAX_ROWS_PER_INVOCATION;
        assert_eq!(limit(2, 4), 46 * rows);
        // One ray a pixel, with no bounce.
        assert_eq!(limit(0, 1), 18 * rows);
        assert_eq!(limit(1, 14), 44 * rows);
    }
}
