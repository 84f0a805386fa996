// The learner's progress through the course, kept in this browser's storage as the course
// runner keeps it in exercise/ (src/exercise/runner.rs): for each exercise its text, the hints
// seen, and what the page's check last found for that text; and the index's cards, which show
// it, with a link to the first exercise not passed.

import * as common from './common.js';

const key = (what, name) => `raystages ${what} ${name}`;

// A text kept before the exercises had names of their own, under `raystages <stage> <module>`
// (each stage's first exercise is named as its module), moves to its name's key, once.
function moveOld(name) {
  const old = Object.keys(localStorage).find((k) => /^raystages stage\d+ /.test(k) && k.split(' ')[2] === name);
  if (old === undefined) return;
  if (localStorage.getItem(key('text', name)) === null) localStorage.setItem(key('text', name), localStorage.getItem(old));
  localStorage.removeItem(old);
}

// The learner's text of the exercise `name`, or null before it is started.
export function text(name) {
  moveOld(name);
  return localStorage.getItem(key('text', name));
}

// Keeps the learner's text; a changed text has not been checked yet.
export function keepText(name, value) {
  if (localStorage.getItem(key('text', name)) === value) return;
  localStorage.setItem(key('text', name), value);
  localStorage.removeItem(key('progress', name));
}

// Forgets the learner's text, and so where they were: not started, as with no file.
export function forget(name) {
  localStorage.removeItem(key('text', name));
  localStorage.removeItem(key('progress', name));
}

// How many hints of the exercise were shown.
export const hintsSeen = (name) => Number(localStorage.getItem(key('hint', name)) ?? 0) || 0;
export const seeHints = (name, n) => localStorage.setItem(key('hint', name), String(n));

// Where the learner is with the exercise `name`: 'not_started' without a text of theirs, else
// what the check last found for the text kept ('not_started' for the starting point as it was
// made, 'not_yet', 'passed'), and 'not_yet' before any check.
export function status(name) {
  if (text(name) === null) return 'not_started';
  return localStorage.getItem(key('progress', name)) ?? 'not_yet';
}

// Records where the learner is, found for the text `checked`, where it is the one kept.
export function record(name, checked, now) {
  if (text(name) === checked) localStorage.setItem(key('progress', name), now);
}

// The course's exercises in order (data/course.json), fetched once.
let course = null;
export const lessons = async () => (course ??= common.json('data/course.json'));

// The exercise after `name` in the course's order, or null after the last.
export async function next(name) {
  const all = (await lessons()).lessons;
  const at = all.findIndex((l) => l.name === name);
  return all[at + 1] ?? null;
}

// The index page: each card's exercises with their progress (the judge's words), and the
// link to the first not passed.
export async function showIndex() {
  const { lessons: all, judge } = await lessons();
  const words = judge.progress;
  for (const item of document.querySelectorAll('li[data-exercise]')) {
    const now = status(item.dataset.exercise);
    const shown = item.querySelector('.progress');
    shown.textContent = words[now];
    shown.dataset.progress = now;
  }
  const first = all.find((l) => status(l.name) !== 'passed');
  const link = document.querySelector('#continue a');
  if (!first) {
    document.getElementById('continue').textContent = 'every exercise passes: well done';
  } else if (all.some((l) => status(l.name) !== 'not_started')) {
    link.href = first.page;
    link.textContent = `Continue with the first exercise not passed: ${first.name}: ${first.title} (${first.stage})`;
  }
  // For the tests, as the stage pages have it.
  window.raystages = { page: { refetched: common.refetched } };
  document.body.dataset.ready = 'yes';
}
