// The check's loop guard, as src/exercise/guard.rs puts it into a learner's text: a loop that
// never ends would hang the trace, so each loop counts its own turns, and past a limit it breaks
// and the pixel's ray count says so. The live view guards an edited module the same way.

const isIdent = (c) => c !== undefined && /^[A-Za-z0-9_]$/.test(c);

// `text` with each `loop`, `for` and `while` given a counter of its own, declared just before it
// and counted first in its body, which breaks past `limit` turns (guard::guarded).
export function guarded(text, limit, overrun) {
  let out = '';
  let i = 0;
  // The loop whose body's `{` is next (after a header's parentheses), and how many so far.
  let opening = null;
  let loops = 0;
  let depth = 0;
  while (i < text.length) {
    if (text.startsWith('//', i)) {
      const newline = text.indexOf('\n', i);
      const end = newline < 0 ? text.length : newline;
      out += text.slice(i, end);
      i = end;
      continue;
    }
    if (opening === null && (i === 0 || !isIdent(text[i - 1]))) {
      const word = ['loop', 'for', 'while'].find((w) => text.startsWith(w, i) && !isIdent(text[i + w.length]));
      if (word) {
        out += `var loop_turns_${loops} = 0u; ${word}`;
        i += word.length;
        opening = loops;
        loops += 1;
        depth = 0;
        continue;
      }
    }
    const c = text[i];
    out += c;
    if (opening !== null) {
      if (c === '(') depth += 1;
      else if (c === ')') depth = Math.max(0, depth - 1);
      else if (c === '{' && depth === 0) {
        const n = opening;
        out += ` loop_turns_${n} += 1u; if loop_turns_${n} > ${limit}u { rays_traced = ${overrun}u; break; }`;
        opening = null;
      }
    }
    i += 1;
  }
  return out;
}

// The page's `modules` ([name, text]) with the loops of each text that is not the course's
// (`course`, by name) guarded: the live view of an edited shader cannot hang the GPU, as the
// window's cannot.
export function guardEdited(modules, course, limit, overrun) {
  return modules.map(([name, text]) => [name, text === course.get(name) ? text : guarded(text, limit, overrun)]);
}
