// The check's loop guard, as src/exercise/guard.rs puts it into a learner's text: a loop that
// never ends would hang the trace, so each loop counts its turns, and past a limit every loop
// breaks and the pixel's ray count says so. The live view guards an edited module the same way.

const isIdent = (c) => c !== undefined && /^[A-Za-z0-9_]$/.test(c);

// `text` with `if loop_guard() { break; }` first in every `loop`, `for` and `while` body, on
// the line the body opens on (guard::guarded, without the guard itself).
function guardLoops(text) {
  let out = '';
  let i = 0;
  // Whether a loop keyword was seen and its body's `{` is next (after a header's parentheses).
  let opening = false;
  let depth = 0;
  while (i < text.length) {
    if (text.startsWith('//', i)) {
      const newline = text.indexOf('\n', i);
      const end = newline < 0 ? text.length : newline;
      out += text.slice(i, end);
      i = end;
      continue;
    }
    if (!opening && (i === 0 || !isIdent(text[i - 1]))) {
      const word = ['loop', 'for', 'while'].find((w) => text.startsWith(w, i) && !isIdent(text[i + w.length]));
      if (word) {
        out += word;
        i += word.length;
        opening = true;
        depth = 0;
        continue;
      }
    }
    const c = text[i];
    out += c;
    if (opening) {
      if (c === '(') depth += 1;
      else if (c === ')') depth = Math.max(0, depth - 1);
      else if (c === '{' && depth === 0) {
        out += ' if loop_guard() { break; }';
        opening = false;
      }
    }
    i += 1;
  }
  return out;
}

// The guard: at most `limit` turns of all the loops for each invocation, past which the
// pixel's ray count is `overrun`.
function guardItself(limit, overrun) {
  return (
    `\n// The check's loop guard (not yours): past ${limit} turns, every loop breaks.\n` +
    'var<private> loop_turns: u32 = 0u;\n' +
    `fn loop_guard() -> bool {\n    loop_turns += 1u;\n    if loop_turns > ${limit}u {\n        rays_traced = ${overrun}u;\n        return true;\n    }\n    return false;\n}\n`
  );
}

// `text` with its loops guarded and the guard appended (guard::guarded).
export const guarded = (text, limit, overrun) => guardLoops(text) + guardItself(limit, overrun);

// The page's `modules` ([name, text]) with the loops of each text that is not the course's
// (`course`, by name) guarded, and the guard after the last of them: the live view of an
// edited shader cannot hang the GPU, as the window's gets wgpu's loop counters.
export function guardEdited(modules, course, limit, overrun) {
  const edited = modules.filter(([name, text]) => text !== course.get(name)).map(([name]) => name);
  const last = edited[edited.length - 1];
  return modules.map(([name, text]) => [name, edited.includes(name) ? guardLoops(text) + (name === last ? guardItself(limit, overrun) : '') : text]);
}
