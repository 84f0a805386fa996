// A stage's exercises on its page, as `--exercise` has them in the window: a menu of the
// stage's exercises; the chosen one's text, kept in the browser (course.js), in its module's
// editor; its check after each edit (exercise.js, or sums.js for stage 1), whose line is the
// Rust Verdict's; Y (or the button) flips between your image and the course's of the setup
// where it failed; H (or the button) the next hint; and on a pass, the link to the next
// exercise.

import * as common from './common.js';
import * as course from './course.js';
import { Judge, isCurrent } from './exercise.js';
import { guarded } from './guard.js';
import { SumsJudge } from './sums.js';

const { $ } = common;
// The failing setup's canvas, read back by the tests.
const setupContext = () => $('setup-image').getContext('2d', { willReadFrequently: true });

class Lesson {
  constructor(stage, exercise, courseText) {
    this.stage = stage;
    this.exercise = exercise;
    this.courseText = courseText;
    this.verdict = null;
    this.shown = 'yours';
    this.checking = null;
    this.pending = null;
    // Counts the restores: a check begun before one is not shown.
    this.generation = 0;
  }

  // The menu's line for exercise `e`, with where the learner is with it.
  label(e) {
    return `${e.name}: ${e.title} (${this.stage.judge.progress[course.status(e.name)]})`;
  }

  // The menu's line for the exercise chosen, after its progress changed.
  relabel() {
    const option = [...$('exercise-menu').options].find((o) => o.value === this.exercise.name);
    if (option) option.textContent = this.label(this.exercise);
  }

  // Whether the learner has started the exercise: their text is kept.
  started() {
    return course.text(this.exercise.name) !== null;
  }

  // The panel, its buttons and keys, on `device`; `setModule(name, text)` puts a text into a
  // module's editor and traces it.
  start(device, setModule) {
    const { exercise, stage } = this;
    this.judge = exercise.checked === 'sums' ? new SumsJudge(device, stage) : new Judge(device, stage);
    const functions = exercise.functions.join(' and ');
    $('exercise').hidden = false;
    $('exercise-title').textContent = `${exercise.name}: ${exercise.title}`;
    $('exercise-start').textContent = `Start the exercise: write ${functions} in ${exercise.module}.wgsl`;
    if (stage.exercises.length > 1) {
      // The menu names the exercise.
      $('exercise-title').hidden = true;
      $('exercise-choice').hidden = false;
      for (const e of stage.exercises) $('exercise-menu').append(new Option(this.label(e), e.name, false, e === exercise));
      $('exercise-menu').addEventListener('change', (e) => {
        const query = new URLSearchParams(location.search);
        query.set('exercise', e.target.value);
        location.search = `?${query}`;
      });
    }
    // A text kept from before the course changed the code around the function may no longer
    // compile: said, as --exercise says it.
    const mine = course.text(exercise.name);
    if (mine !== null && !isCurrent(exercise, mine)) {
      $('exercise-note').textContent = `Your ${exercise.module}.wgsl, kept in this browser, has code around ${functions} that is not the course's now: if it no longer compiles, start the exercise again and copy your function in.`;
    }
    $('exercise-start').addEventListener('click', () => {
      const kept = course.text(exercise.name);
      if (kept !== null && kept !== exercise.start && !confirm('Replace your text with the starting point?')) return;
      course.keepText(exercise.name, exercise.start);
      $('exercise-note').textContent = '';
      setModule(exercise.module, exercise.start);
      this.check(exercise.start);
    });
    $('exercise-restore').addEventListener('click', () => {
      this.generation += 1;
      course.forget(exercise.name);
      this.relabel();
      $('exercise-note').textContent = '';
      this.show(null);
      setModule(exercise.module, this.courseText);
    });
    $('exercise-check').addEventListener('click', () => this.check(this.current()));
    $('exercise-hint').addEventListener('click', () => this.nextHint());
    $('exercise-flip').addEventListener('click', () => this.flip());
    window.addEventListener('keydown', (e) => {
      if (!common.forThePage(e)) return;
      const action = stage.actions[e.key]?.name;
      if (action === 'FlipExercise') this.flip();
      else if (action === 'Hint') this.nextHint();
      else return;
      e.preventDefault();
    });
    this.showHints();
    if (this.started()) this.check(course.text(exercise.name));
  }

  // The text in the exercise's module's editor.
  current() {
    return document.querySelector(`textarea[data-module="${this.exercise.module}"]`)?.value ?? this.courseText;
  }

  // An edit of module `name`: the exercise's, once started, is kept and checked.
  edited(name, text) {
    if (name !== this.exercise.module || !this.started()) return;
    course.keepText(this.exercise.name, text);
    this.check(text);
  }

  // Checks `text`, after any check in progress; of the texts asked for meanwhile, the newest.
  check(text) {
    this.pending = text;
    this.checking ??= (async () => {
      while (this.pending !== null) {
        const next = this.pending;
        this.pending = null;
        await this.checkOnce(next);
      }
      this.checking = null;
    })();
    return this.checking;
  }

  async checkOnce(text) {
    const { exercise, generation } = this;
    $('verdict').dataset.state = 'checking';
    let verdict;
    try {
      verdict = await this.judge.check(exercise, text, (name, i, n) => {
        if (generation === this.generation) $('verdict').textContent = `checking: ${name} (${i + 1} of ${n})…`;
      });
    } catch (e) {
      console.error(e);
      if (generation !== this.generation) return;
      this.show(null);
      $('verdict').textContent = `the check failed: ${e.message}`;
      $('verdict').dataset.state = 'failed';
      return;
    }
    if (generation !== this.generation) return;
    verdict.text = text;
    const passes = verdict.outcome.kind === 'passed';
    course.record(exercise.name, text, text === exercise.start ? 'not_started' : passes ? 'passed' : 'not_yet');
    this.relabel();
    this.show(verdict);
    if (passes) await this.showNext();
  }

  // Shows `verdict` (null for none): its line, and the images of a setup that differs.
  show(verdict) {
    this.verdict = verdict;
    $('verdict').textContent = verdict?.line ?? '';
    $('verdict').dataset.state = verdict ? (verdict.outcome.kind === 'passed' ? 'passed' : 'not-yet') : '';
    $('exercise-next').hidden = true;
    const differs = verdict?.outcome.kind === 'differs';
    $('flip').hidden = !differs;
    $('setup-image').hidden = !differs;
    this.shown = 'yours';
    if (differs) this.draw();
  }

  // The failing setup's image shown: yours or the course's.
  draw() {
    const o = this.verdict.outcome;
    const canvas = $('setup-image');
    [canvas.width, canvas.height] = [o.size, o.size];
    const bytes = this.shown === 'yours' ? o.yours : o.course;
    setupContext().putImageData(new ImageData(new Uint8ClampedArray(bytes), o.size, o.size), 0, 0);
    const other = this.shown === 'yours' ? "the course's" : 'yours';
    $('flip-caption').textContent = `${o.where.setup}: ${this.shown === 'yours' ? 'yours' : "the course's"}`;
    $('exercise-flip').textContent = `Show ${other} (Y)`;
  }

  // Y: the other image of the failing setup.
  flip() {
    if (this.verdict?.outcome.kind !== 'differs') return;
    this.shown = this.shown === 'yours' ? 'course' : 'yours';
    this.draw();
  }

  // The hints seen so far, and the button for the next.
  showHints() {
    const { hints, name } = this.exercise;
    const seen = Math.min(course.hintsSeen(name), hints.length);
    $('hints').replaceChildren(
      ...hints.slice(0, seen).map((hint, i) => {
        const p = document.createElement('p');
        p.textContent = `hint ${i + 1} of ${hints.length}: ${hint}`;
        return p;
      }),
    );
    $('exercise-hint').disabled = seen >= hints.length;
    $('exercise-hint').textContent = seen >= hints.length ? 'No more hints' : `A hint (H: ${seen + 1} of ${hints.length})`;
  }

  // H: the next hint, remembered for the exercise as `--hint` remembers it.
  nextHint() {
    const { hints, name } = this.exercise;
    course.seeHints(name, Math.min(course.hintsSeen(name) + 1, hints.length));
    this.showHints();
  }

  // After a pass: the link to the next exercise of the course.
  async showNext() {
    const next = await course.next(this.exercise.name);
    const shown = $('exercise-next');
    if (next) {
      const link = document.createElement('a');
      link.href = next.page;
      link.textContent = `${next.name}: ${next.title} (${next.stage})`;
      shown.replaceChildren('Next: ', link);
    } else {
      shown.textContent = 'That was the last exercise of the course.';
    }
    shown.hidden = false;
  }

  // For the tests: the last verdict, the check in progress, the images shown, the guard.
  api() {
    const images = () => this.verdict?.outcome.kind === 'differs' ? this.verdict.outcome : null;
    return {
      name: this.exercise.name,
      idle: async () => {
        while (this.checking) await this.checking;
        return this.verdict?.line ?? null;
      },
      verdict: () => (this.verdict ? { line: this.verdict.line, kind: this.verdict.outcome.kind, text: this.verdict.text, shown: this.shown } : null),
      image: (which) => (images() ? common.base64(images()[which]) : null),
      shownImage: () => {
        const canvas = $('setup-image');
        return common.base64(new Uint8Array(setupContext().getImageData(0, 0, canvas.width, canvas.height).data.buffer));
      },
      course: async (index) => {
        const setup = (await this.judge.setups(this.exercise))[index];
        return common.base64((await this.judge.courseView(this.exercise, index, setup)).image);
      },
      guarded: (text, limit) => guarded(text, limit, this.stage.judge.overrun),
      status: () => course.status(this.exercise.name),
    };
  }
}

// The exercise the page's address names (`?exercise=`), else the stage's first; its kept text
// put into `sources` in place of the course's module.
export function choose(stage, sources) {
  const asked = new URLSearchParams(location.search).get('exercise');
  const exercise = stage.exercises.find((e) => e.name === asked) ?? stage.exercises[0];
  if (!exercise) return null;
  const courseText = sources.get(exercise.module);
  if (course.text(exercise.name) !== null) sources.set(exercise.module, course.text(exercise.name));
  return new Lesson(stage, exercise, courseText);
}
