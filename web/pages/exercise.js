// The exercise's check, as src/exercise/ makes it: where two images differ and the line that
// says so (where_line.rs), and the judge (judge.rs), which traces the learner's module, its
// loops guarded (guard.js), beside the course's in every setup the framework exported, in
// order, and stops at the first where they differ. Its words are the Rust Verdict's.

import { countDiffering, farthest } from './check.js';
import * as common from './common.js';
import { guarded } from './guard.js';
import { SetupTracer } from './tracer.js';

// What the object-id image's pixel at byte `i` shows, by the setup's exported names
// (where_line::object_name): red is the object plus one, green the sky box's face.
const objectName = (names, objects, i) => (objects[i] < names.objects.length ? names.objects[objects[i]] : (names.room[objects[i + 1]] ?? names.room_other));

// The channels that carry a quarter or more of the difference.
function channels(sums) {
  const total = sums[0] + sums[1] + sums[2];
  const big = ['red', 'green', 'blue'].filter((_, k) => sums[k] * 4 >= total);
  return big.length === 3 ? 'in every channel' : `in ${big.join(' and ')}`;
}

// Whether `yours` differs from `course` (RGBA bytes of `size` x `size`) in more pixels than
// `closeness` lets pass.
export function anyDiffer(course, yours, closeness) {
  return countDiffering(course, yours, closeness.channel).pixels > closeness.pixels;
}

// Where `yours` differs from `course` past `closeness`, or null (where_line::compare): the
// box round the differing pixels, the objects they lie on in the course's object-id image
// `objects`, the most first, and the channel.
export function compare(setup, course, yours, objects, closeness) {
  const size = setup.size;
  let pixels = 0;
  const columns = [Infinity, 0];
  const rows = [Infinity, 0];
  const on = [];
  const sums = [0, 0, 0];
  let signed = 0;
  let largest = 0;
  for (let i = 0; i < course.length; i += 4) {
    if (farthest(course, yours, i) <= closeness.channel) continue;
    const [x, y] = [(i / 4) % size, Math.floor(i / 4 / size)];
    pixels += 1;
    [columns[0], columns[1]] = [Math.min(columns[0], x), Math.max(columns[1], x)];
    [rows[0], rows[1]] = [Math.min(rows[0], y), Math.max(rows[1], y)];
    for (let k = 0; k < 3; k++) {
      const d = Math.abs(course[i + k] - yours[i + k]);
      sums[k] += d;
      signed += yours[i + k] - course[i + k];
      largest = Math.max(largest, d);
    }
    const name = objectName(setup.objects, objects, i);
    const found = on.find((o) => o[0] === name);
    if (found) found[1] += 1;
    else on.push([name, 1]);
  }
  if (pixels <= closeness.pixels) return null;
  on.sort((a, b) => b[1] - a[1] || (a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : 0));
  const of = size * size;
  return { setup: setup.name, pixels, of, columns, rows, objects: on.slice(0, 3), channel: channels(sums), largest, brighter: signed > 0 };
}

// "in the light moved, 1234 of 65536 pixels differ (x 120-300, y 40-210), on the sphere (980)
// and the box (254), in red (yours darker, by up to 168/255)", as Where's Display.
export function whereLine(w) {
  const on = w.objects.map(([name, n]) => `${name} (${n})`);
  const joined = on.length <= 1 ? (on[0] ?? '') : `${on.slice(0, -1).join(', ')} and ${on[on.length - 1]}`;
  const [x, y] = [w.columns, w.rows];
  return `in ${w.setup}, ${w.pixels} of ${w.of} pixels differ (x ${x[0]}-${x[1]}, y ${y[0]}-${y[1]}), on ${joined}, ${w.channel} (yours ${w.brighter ? 'brighter' : 'darker'}, by up to ${w.largest}/255)`;
}

// "1.00 rays per pixel (max 1)", as RayStats's Display: the mean to two places, a tie rounded
// to even as Rust rounds it (exactly, from the whole numbers).
function rayStats({ total, max, pixels }) {
  const r = (total * 100) % pixels;
  let q = (total * 100 - r) / pixels;
  if (2 * r > pixels || (2 * r === pixels && q % 2 === 1)) q += 1;
  return `${Math.floor(q / 100)}.${String(q % 100).padStart(2, '0')} rays per pixel (max ${max})`;
}

// The verdict's line, as Verdict's Display.
export function verdictLine(verdict) {
  const o = verdict.outcome;
  switch (o.kind) {
    case 'passed':
      return `passed: the same as the course's in all ${verdict.matched.length} setups (${verdict.matched.join(', ')})`;
    case 'does_not_compile':
      return `not yet: it does not compile: ${o.reason}`;
    case 'loop_never_ends':
      return `not yet: the loop never ends: does every path pop or break? (in ${o.setup}, a pixel's loops ran past the check's limit, far more turns than the course's ray tree takes)`;
    case 'differs':
      return `not yet: ${whereLine(o.where)}`;
    case 'rays_differ': {
      const why =
        o.yours.total > o.course.total
          ? " (a ray traced that the course's does not, or a shadow ray counted as the tree's: shadow rays are closest_hit's, not trace's)"
          : " (a ray the course's traces is missing)";
      return `not yet: in ${o.setup}, your image is the course's, but your ray tree is not: ${rayStats(o.yours)}, where the course's has ${rayStats(o.course)}${why}`;
    }
    case 'sums_differ':
      return `not yet: in ${o.setup}, ${o.wrong} of ${o.of} sums differ from the course's; the first is sum[${o.first[0]}]: ${o.first[2]}, where the course's is ${o.first[1]}`;
    default:
      throw new Error(`no verdict ${o.kind}`);
  }
}

// `text` without the function `name` and the comment lines right above it, as src/exercise
// reads a module's functions, or null where it has no such function.
function without(text, name) {
  const at = text === null ? -1 : text.search(new RegExp(`^fn ${name}\\(`, 'm'));
  if (at < 0) return null;
  let start = at;
  while (start > 0) {
    const previous = text.lastIndexOf('\n', start - 2) + 1;
    if (!/^(\/\/|@)/.test(text.slice(previous, start))) break;
    start = previous;
  }
  const close = text.indexOf('\n}', at);
  return text.slice(0, start) + (close < 0 ? '' : text.slice(close + 2));
}

// Whether `text` is the exercise's starting point with only its functions written: the
// course's module as it is now around them (Exercise::is_current).
export const isCurrent = (exercise, text) => exercise.functions.reduce(without, text) === exercise.functions.reduce(without, exercise.start);

// The check of image exercises on `device`: the course's images kept per setup, the setups
// and the modules' texts fetched once. `stage` is a stage.json (its bindings, pink and judge).
export class Judge {
  constructor(device, stage) {
    this.tracer = new SetupTracer(device, stage.bindings, stage.pink);
    this.judge = stage.judge;
    this.files = new Map();
    this.course = new Map();
  }

  // A file of the site, fetched once.
  fetched(path, as) {
    if (!this.files.has(path)) {
      const got = as === 'json' ? common.json(path) : common.text(path);
      this.files.set(path, got);
      got.catch(() => this.files.delete(path));
    }
    return this.files.get(path);
  }

  // The exercise's setups, as exported.
  async setups(exercise) {
    return (await this.fetched(exercise.setups, 'json')).setups;
  }

  // The setup's shader: its prelude, then its stage's modules, the course's but where `texts`
  // gives another.
  async composed(setup, texts = {}) {
    const modules = await Promise.all(setup.modules.map(async (name) => [name, texts[name] ?? (await this.fetched(`shaders/${name}.wgsl`))]));
    return common.compose(setup.prelude, modules);
  }

  // The course's images of setup `index` of `exercise`: its render, and its object-id image
  // once asked for; each traced once.
  async courseView(exercise, index, setup, objects = false) {
    const key = `${exercise.name}/${index}`;
    if (!this.course.has(key)) this.course.set(key, {});
    const view = this.course.get(key);
    view.traced ??= this.tracer.trace(setup, await this.composed(setup), `${exercise.name}: the course's`, true);
    if (objects) {
      const texts = { main: await this.fetched(`shaders/${setup.object_id}.wgsl`) };
      view.objects ??= this.tracer.trace(setup, await this.composed(setup, texts), 'object ids').then((t) => t.image);
    }
    try {
      const { image, rays } = await view.traced;
      return { image, rays, objects: objects ? await view.objects : null };
    } catch (e) {
      this.course.delete(key);
      throw e;
    }
  }

  // Checks `text` as the learner's module of `exercise`; `onSetup(name, index, count)` is told
  // each setup as it starts. The verdict: its outcome, the setups matched before it, its line
  // and, where the images differ, both images of that setup.
  async check(exercise, text, onSetup = () => {}) {
    const setups = await this.setups(exercise);
    const verdict = { exercise: exercise.name, outcome: { kind: 'passed' }, matched: [] };
    for (const [index, setup] of setups.entries()) {
      onSetup(setup.name, index, setups.length);
      const outcome = await this.checkSetup(exercise, index, setup, text);
      if (outcome.kind !== 'passed') {
        verdict.outcome = outcome;
        break;
      }
      verdict.matched.push(setup.name);
    }
    verdict.line = verdictLine(verdict);
    return verdict;
  }

  async checkSetup(exercise, index, setup, text) {
    const closeness = this.judge.closeness;
    const course = await this.courseView(exercise, index, setup);
    const texts = { [exercise.module]: guarded(text, setup.limit, this.judge.overrun) };
    let traced;
    try {
      traced = await this.tracer.trace(setup, await this.composed(setup, texts), `${exercise.name}: yours`, true);
    } catch (e) {
      if (!(e instanceof common.CompileError)) throw e;
      return { kind: 'does_not_compile', reason: e.message.split('\n')[0] };
    }
    if (traced.rays.max >= this.judge.overrun) return { kind: 'loop_never_ends', setup: setup.name };
    if (!anyDiffer(course.image, traced.image, closeness)) {
      // The same image from another ray tree: rays the cut-off should skip, say.
      if (traced.rays.total !== course.rays.total) return { kind: 'rays_differ', setup: setup.name, yours: traced.rays, course: course.rays };
      return { kind: 'passed' };
    }
    const { objects } = await this.courseView(exercise, index, setup, true);
    const where = compare(setup, course.image, traced.image, objects, closeness);
    return { kind: 'differs', where, size: setup.size, yours: traced.image, course: course.image, objects };
  }
}
