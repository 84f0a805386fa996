// What every page shares: fetching the exported data, composing WGSL as the framework does
// (src/shader.rs, `compose`), naming the module and line of a compile error, and the
// editable module list.

export const $ = (id) => document.getElementById(id);

// Fetches that had to be asked again, for the tests to report.
export const refetched = [];

// A file of the site. A request that has not answered in 10 s is asked again (three times in
// all) rather than left to hang the page: headless Chromium on a busy machine was seen to stall
// one now and then.
export async function fetchOk(path) {
  for (let attempt = 1; ; attempt++) {
    const abort = new AbortController();
    const timer = setTimeout(() => abort.abort(), 10000);
    try {
      const response = await fetch(path, { signal: abort.signal, cache: 'no-store' });
      if (!response.ok) throw new Error(`${path}: HTTP ${response.status}`);
      // The body too, so that a stall while reading it is asked again as well.
      const body = await response.arrayBuffer();
      return new Response(body, { status: response.status, headers: response.headers });
    } catch (e) {
      if (abort.signal.aborted && attempt < 3) {
        refetched.push(path);
        continue;
      }
      throw abort.signal.aborted ? new Error(`${path}: no answer from the server in 10 s`) : e;
    } finally {
      clearTimeout(timer);
    }
  }
}

// An image file's RGBA bytes, as the lecture samples its images: as they are, with no colour
// management. Decoded on the CPU (a 2D canvas read back), since headless Chromium without a GPU
// cannot copy an image into a WebGPU texture directly.
export async function decodePng(path, width, height) {
  const blob = await (await fetchOk(path)).blob();
  const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  if (bitmap.width !== width || bitmap.height !== height) {
    throw new Error(`${path} is ${bitmap.width}x${bitmap.height}, not ${width}x${height}`);
  }
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  context.drawImage(bitmap, 0, 0);
  return context.getImageData(0, 0, width, height).data;
}

// A failure outside any frame (no WebGPU, a missing file) is shown on the page, not only in
// the console.
for (const event of ['error', 'unhandledrejection']) {
  window.addEventListener(event, (e) => {
    const error = e.reason ?? e.error ?? e.message;
    const shown = document.getElementById('error');
    if (shown) shown.textContent = `error: ${error?.message ?? error}`;
  });
}

export const json = async (path) => (await fetchOk(path)).json();
export const text = async (path) => (await fetchOk(path)).text();

// The texts of the modules `names`, by name, as the site serves them.
export async function moduleTexts(names) {
  const texts = new Map();
  await Promise.all(names.map(async (name) => texts.set(name, await text(`shaders/${name}.wgsl`))));
  return texts;
}

// Lines as Rust's `str::lines` counts them: a final newline ends the last line, it does not
// start another.
function lineCount(body) {
  if (body === '') return 0;
  return body.split('\n').length - (body.endsWith('\n') ? 1 : 0);
}

// The prelude, then each module under a `// ---- name.wgsl ----` header: the same text as the
// binary's (a test compares them), with each part's first line to name where an error is.
export function compose(prelude, modules) {
  let source = '';
  const parts = [];
  let line = 1;
  for (const [name, body] of [['prelude', prelude], ...modules]) {
    line += 1;
    parts.push([line, name]);
    source += `// ---- ${name}.wgsl ----\n` + body;
    if (body !== '' && !body.endsWith('\n')) source += '\n';
    line += lineCount(body);
  }
  return { source, parts };
}

// "stack.wgsl line 12" for a line of the composed source.
export function locate(parts, line) {
  for (let i = parts.length - 1; i >= 0; i--) {
    const [first, name] = parts[i];
    if (first <= line) return `${name}.wgsl line ${line - first + 1}`;
  }
  return `line ${line}`;
}

// A shader that does not compile: its messages, each with its module and line.
export class CompileError extends Error {}

// The device's error scopes are one stack for the whole page: the frames and the exercise's
// check each compile in their turn (`inTurn(device, work)`), so that an error is caught by the
// scope of the code that made it, not by one pushed meanwhile by the other.
const turns = new WeakMap();
export function inTurn(device, work) {
  const run = (turns.get(device) ?? Promise.resolve()).then(work);
  turns.set(device, run.catch(() => {}));
  return run;
}

// Compiles `composed` (from `compose`), throwing a CompileError that names module and line. The
// error scope keeps an invalid module from reaching the console as an uncaptured error: the page
// shows it instead.
export function shaderModule(device, composed, label) {
  return inTurn(device, async () => {
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ label, code: composed.source });
    const info = await module.getCompilationInfo();
    const scoped = await device.popErrorScope();
    const errors = info.messages.filter((m) => m.type === 'error');
    if (errors.length > 0) {
      throw new CompileError(errors.map((m) => `${locate(composed.parts, m.lineNum)}: ${m.message}`).join('\n'));
    }
    if (scoped) throw new CompileError(scoped.message);
    return module;
  });
}

// The module list beside the image, the stage's new modules first and open, each editable.
// `onEdit(name, text)` is called a moment after typing stops.
export function moduleEditors(container, names, added, sources, onEdit) {
  const order = [...names.filter((n) => added.includes(n)), ...names.filter((n) => !added.includes(n))];
  for (const name of order) {
    const details = document.createElement('details');
    details.open = added.includes(name);
    const summary = document.createElement('summary');
    summary.textContent = `${name}.wgsl${added.includes(name) ? ' (new in this stage)' : ''}`;
    const area = document.createElement('textarea');
    area.spellcheck = false;
    area.wrap = 'off';
    area.dataset.module = name;
    area.value = sources.get(name);
    area.rows = Math.min(40, lineCount(area.value) + 1);
    let timer = null;
    area.addEventListener('input', () => {
      clearTimeout(timer);
      timer = setTimeout(() => onEdit(name, area.value), 150);
    });
    details.append(summary, area);
    container.append(details);
  }
}

// A closed, read-only text view in `container`, under `title`; returns its text area.
export function readOnlyView(container, title) {
  const details = document.createElement('details');
  const summary = document.createElement('summary');
  summary.textContent = title;
  const area = document.createElement('textarea');
  area.readOnly = true;
  area.spellcheck = false;
  area.wrap = 'off';
  area.rows = 20;
  details.append(summary, area);
  container.append(details);
  return area;
}

// Bytes as base64, for the tests' readback through the DevTools protocol.
export function base64(bytes) {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary);
}

// Whether to show the image on a WebGPU canvas: everywhere but headless Chromium, whose GPU
// process cannot present one without a GPU (it loses the device at the first frame). `?canvas=2d`
// or `?canvas=webgpu` in the page's address decides instead.
export function canvasPresents() {
  const asked = new URLSearchParams(location.search).get('canvas');
  if (asked) return asked !== '2d';
  return !/HeadlessChrome/.test(navigator.userAgent);
}

// The adapter and device; else the page says what is missing, and this throws it.
export async function requestDevice() {
  try {
    if (!navigator.gpu) {
      throw new Error('this browser has no WebGPU (Chrome or Edge 113+, or Chromium with --enable-unsafe-webgpu)');
    }
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) throw new Error('WebGPU found no adapter on this machine');
    const made = await adapter.requestDevice();
    made.addEventListener('uncapturederror', (e) => console.error(`WebGPU: ${e.error.message}`));
    return { adapter, device: made };
  } catch (e) {
    $('error').textContent = e.message;
    throw e;
  }
}

// The page's header: the stage's name and title, its Program in the book, its guide page, and
// `change`, the modules it adds and drops.
export function showHeader(stage, change) {
  document.title = `raystages ${stage.name}: ${stage.title}`;
  $('title').textContent = `${stage.name}: ${stage.title}`;
  $('program').textContent = `the book's Program ${stage.program}`;
  $('guide').href = stage.guide;
  $('change').textContent = change.join('  ');
}

// Whether a key press is the page's: not while typing in an editor, or while a control has the
// focus (it takes the arrows), nor with a modifier held.
export function forThePage(e) {
  const typing = e.target instanceof HTMLTextAreaElement || e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
  return !(typing || e.ctrlKey || e.metaKey || e.altKey);
}
