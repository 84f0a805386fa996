// A ray stage's page: the stage's compute shader on WebGPU, shown through the window's display
// pass, with the window's controls and the stage's modules, editable. Everything it traces comes
// from the data the framework exported (`data/<stage>/`): this file only puts it together, as
// src/tracer/ does.

import * as common from './common.js';
import * as trace from './tracer.js';
import { choose } from './lesson.js';
import { guardEdited } from './guard.js';

const { $ } = common;
const stageName = document.body.dataset.stage;
// How far the page got, for a test that waits on it.
const step = (what) => {
  document.body.dataset.step = what;
};
step('fetching the data');
const stage = await common.json(`data/${stageName}/stage.json`);
const query = new URLSearchParams(location.search);
const sceneName = query.get('scene') ?? stage.scenes[0].name;
// As the window's --converge: the most samples per pixel averaged while nothing changes.
let converge = Math.min(stage.samples.length, Math.max(1, Number(query.get('converge') ?? stage.samples.length) || 1));
if (!stage.scenes.some((s) => s.name === sceneName)) {
  throw new Error(`${stageName} has no scene ${sceneName}`);
}
const sceneDir = `data/${stageName}/${sceneName}`;
const scene = await common.json(`${sceneDir}/scene.json`);
const sources = new Map();
await Promise.all(
  stage.modules.map(async (name) => sources.set(name, await common.text(`shaders/${name}.wgsl`))),
);
const displaySource = await common.text('shaders/display.wgsl');

// The exercise chosen (lesson.js): the learner's text of its module, kept in the browser's
// storage, in place of the course's, until the course's module is brought back.
const courseSources = new Map(sources);
const lesson = choose(stage, sources);
const home = new Uint8Array(await (await common.fetchOk(`${sceneDir}/${scene.uniform}`)).arrayBuffer());
if (home.length !== stage.uniform_size) throw new Error(`uniform.bin has ${home.length} bytes, not ${stage.uniform_size}`);

// The page's header, the scene menu and the key table.
document.title = `raystages ${stage.name}: ${stage.title}`;
$('title').textContent = `${stage.name}: ${stage.title}`;
$('program').textContent = `the book's Program ${stage.program}`;
$('guide').href = stage.guide;
const change = [...stage.added.map((m) => `+ ${m}.wgsl`), ...stage.removed.map((m) => `− ${m}.wgsl`)];
$('change').textContent = change.join('  ');
for (const s of stage.scenes) {
  const option = new Option(`${s.name}: ${s.about}`, s.name, false, s.name === sceneName);
  $('scene').append(option);
}
$('scene').hidden = stage.scenes.length < 2;
$('scene').addEventListener('change', (e) => {
  location.search = `?scene=${encodeURIComponent(e.target.value)}`;
});
for (const [keys, does] of stage.keys.filter(([k]) => k !== 'Esc')) {
  const row = document.createElement('tr');
  row.innerHTML = `<th></th><td></td>`;
  row.children[0].textContent = keys;
  row.children[1].textContent = does;
  $('keys').append(row);
}

// What the controls change: the uniform's bytes at the offsets the framework exported, the
// method (a pipeline constant) and the depth.
const uniform = home.slice();
const view = new DataView(uniform.buffer);
const field = (path) => stage.fields[path].offset;
const f32 = Math.fround;
const homeLight = [0, 1, 2].map((i) => view.getFloat32(field('light.position') + 4 * i, true));
// Far and scale (src/placement.rs): indices into the sliders' stops.
const P = scene.placement;
const state = {
  cameraMoved: false,
  method: 0,
  depth: scene.depth,
  orbit: { yaw: 0, pitch: 0, distance: f32(scene.orbit.distance) },
  light: [...homeLight],
  far: P.home[0],
  scale: P.home[1],
  sky: 'sea',
};
const atHome = (now) => now.far === P.home[0] && now.scale === P.home[1];
const describePlacement = (now) => `far ${P.far[now.far].label}, scale ${P.scale[now.scale].label}`;
// The objects' geometry at every pair of stops (placed.json), fetched when first needed.
let placed = null;
// A point of the scene at home where the sliders put it, as Scene::placed does: in f64 from the
// f32 the shader would have, then rounded to f32 once.
function place(p, now) {
  if (atHome(now)) return p;
  const [c, s, o] = [P.centre, P.scale[now.scale].value, P.far[now.far].offset];
  return p.map((v, k) => f32(c[k] + (f32(v) - c[k]) * s + o[k]));
}

// Column-major 4 x 4 products, as glam's Mat4.
function mul(a, b) {
  const out = new Array(16).fill(0);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      for (let k = 0; k < 4; k++) out[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    }
  }
  return out;
}
const rotationY = (a) => [Math.cos(a), 0, -Math.sin(a), 0, 0, 1, 0, 0, Math.sin(a), 0, Math.cos(a), 0, 0, 0, 0, 1];
const rotationX = (a) => [1, 0, 0, 0, 0, Math.cos(a), Math.sin(a), 0, 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 0, 1];
const translationZ = (z) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, z, 1];

// The window's orbit (src/controls.rs): around the origin, at its distance.
function orbitCamera({ yaw, pitch, distance }) {
  return mul(mul(rotationY(yaw), rotationX(pitch)), translationZ(distance));
}

// The uniform for the settings `now` (a copy of `state` taken when the frame began), for its
// sample `sample` (0: the lecture's ray through each pixel's corner).
function writeUniform(now, sample = 0) {
  const camera = field('camera.world_from_camera');
  if (now.cameraMoved) {
    orbitCamera(now.orbit).forEach((v, i) => view.setFloat32(camera + 4 * i, v, true));
  } else {
    uniform.set(home.subarray(camera, camera + 64), camera);
  }
  const at = camera + 48;
  const eye = place([0, 1, 2].map((i) => view.getFloat32(at + 4 * i, true)), now);
  eye.forEach((v, i) => view.setFloat32(at + 4 * i, v, true));
  // A later sample: the image plane slid by the sample's offset, as src/progressive.rs shears
  // the camera (its third column plus the first two, scaled).
  const [dx, dy] = stage.samples[sample];
  if (sample > 0) {
    const col = (c) => [0, 1, 2].map((i) => view.getFloat32(camera + 16 * c + 4 * i, true));
    const [x, y, z] = [col(0), col(1), col(2)];
    const [a, b] = [f32((-2 * dx) / height), f32((-2 * dy) / height)];
    [0, 1, 2].forEach((i) => view.setFloat32(camera + 32 + 4 * i, f32(f32(f32(a * x[i]) + f32(b * y[i])) + z[i]), true));
  }
  place(now.light, now).forEach((v, i) => view.setFloat32(field('light.position') + 4 * i, v, true));
  view.setUint32(field('params.max_depth'), now.depth, true);
}

// The settings as they are now: a frame traces these, whatever a key changes meanwhile.
const snapshot = () => ({ ...state, orbit: { ...state.orbit }, light: [...state.light] });

// The device, the images and the pipelines.
step('asking for a device');
const presents = common.canvasPresents();
let gpu;
try {
  gpu = await common.requestDevice();
} catch (e) {
  $('error').textContent = e.message;
  throw e;
}
const { device } = gpu;
const { width, height } = scene;
const canvas = $('image');
canvas.width = width;
canvas.height = height;
// The display pass draws into the canvas where the browser can present WebGPU; elsewhere
// (headless Chromium without a GPU) into a texture of its own, copied to a 2D canvas.
const context = canvas.getContext(presents ? 'webgpu' : '2d');
const canvasFormat = presents ? navigator.gpu.getPreferredCanvasFormat() : 'rgba8unorm';
const screen = presents
  ? null
  : device.createTexture({ label: 'screen', size: [width, height], format: canvasFormat, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
if (presents) context.configure({ device, format: canvasFormat, alphaMode: 'opaque' });

const b = stage.bindings;
const bindLayout = trace.bindLayout(device, b);
const pipelineLayout = device.createPipelineLayout({ label: 'tracer', bindGroupLayouts: [bindLayout] });
const uniformBuffer = device.createBuffer({ label: 'scene', size: home.length, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
const output = device.createTexture({
  label: 'ray traced image',
  size: [width, height],
  format: 'rgba8unorm',
  usage: GPUTextureUsage.STORAGE_BINDING | GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_SRC | GPUTextureUsage.COPY_DST,
});
const counts = device.createTexture({
  label: 'rays per pixel',
  size: [width, height],
  format: 'r32uint',
  usage: GPUTextureUsage.STORAGE_BINDING | GPUTextureUsage.COPY_SRC,
});
const [layerWidth, layerHeight] = scene.layer_size;
const layers = device.createTexture({
  label: 'textures',
  size: [layerWidth, layerHeight, scene.layers.length],
  format: 'rgba8unorm',
  usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
});
step('loading the textures');
await Promise.all(
  scene.layers.map(async (file, z) => {
    const rgba = await common.decodePng(`${sceneDir}/${file}`, layerWidth, layerHeight);
    device.queue.writeTexture({ texture: layers, origin: [0, 0, z] }, rgba, { bytesPerRow: layerWidth * 4 }, [layerWidth, layerHeight]);
  }),
);
// L and the checkbox: the sky box's labelled faces (data/sky/), or the sea's (the scene's own
// layers). All six are decoded first, and written over the layers they fill before the next
// fresh frame (`applySky`), after the frame in progress: no sample of one sky mixes with the
// other's. A later press wins over one still decoding.
let skyAsked = 0;
let pendingSky = null;
async function showSky(which) {
  const asked = ++skyAsked;
  const files = which === 'labelled' ? scene.sky.labelled : scene.sky.sea.map((f) => `${sceneDir}/${f}`);
  const faces = await Promise.all(files.map((file) => common.decodePng(file, layerWidth, layerHeight)));
  if (asked !== skyAsked) return running;
  pendingSky = { which, faces };
  return request();
}
function applySky() {
  if (!pendingSky) return;
  scene.sky.layers.forEach((z, i) => {
    device.queue.writeTexture({ texture: layers, origin: [0, 0, z] }, pendingSky.faces[i], { bytesPerRow: layerWidth * 4 }, [layerWidth, layerHeight]);
  });
  state.sky = pendingSky.which;
  $('labelled').checked = state.sky === 'labelled';
  pendingSky = null;
}
const sampler = trace.sampler(device);
const bindGroup = device.createBindGroup({
  label: 'tracer',
  layout: bindLayout,
  entries: [
    { binding: b.output, resource: output.createView() },
    { binding: b.scene, resource: { buffer: uniformBuffer } },
    { binding: b.textures, resource: layers.createView({ dimension: '2d-array' }) },
    { binding: b.sampler, resource: sampler },
    { binding: b.ray_counts, resource: counts.createView() },
  ],
});

// The window's display program: one triangle over the canvas, showing the image texel for texel.
step('making the display pipeline');
const displayModule = await common.shaderModule(device, common.compose('', [['display', displaySource]]), 'display');
const display = await device.createRenderPipelineAsync({
  label: 'display',
  layout: 'auto',
  vertex: { module: displayModule, entryPoint: 'vs_main' },
  fragment: { module: displayModule, entryPoint: 'fs_main', targets: [{ format: canvasFormat }] },
});
const displayGroup = device.createBindGroup({
  layout: display.getBindGroupLayout(0),
  entries: [{ binding: 0, resource: output.createView() }],
});

// The prelude that Rust generates for the scene and the depth, shown read only before the
// modules: the constants, the objects, and the code shaped for the machine (docs/speed.md).
const preludeView = common.readOnlyView($('prelude'), 'prelude (generated by the framework, read only)');

// The composed shader for the current depth: the prelude the framework generated for the
// scene, then its part for the stack at this depth, then the modules as edited, an edited
// one's loops guarded as the check guards them (exercise.js).
function composed(depth = state.depth, now = state) {
  let prelude = scene.prelude + scene.stacks[String(scene.stack_sizes[depth])];
  if (!atHome(now)) prelude = prelude.replace(P.objects, () => placed[`${now.far},${now.scale}`]);
  if (preludeView.value !== prelude) preludeView.value = prelude;
  const modules = stage.modules.map((name) => [name, sources.get(name)]);
  return common.compose(prelude, guardEdited(modules, courseSources, scene.guard_limits[depth], stage.judge.overrun));
}

// Pipelines by their whole source and method, until an edit changes the modules.
let pipelines = new Map();
async function pipeline(now) {
  // This frame's cache: an edit while it compiles starts a new one, which this frame's
  // pipeline, made from the old text, must not enter.
  const cache = pipelines;
  const shader = composed(now.depth, now);
  const method = stage.methods[now.method];
  const key = `${method.name}\n${shader.source}`;
  if (!cache.has(key)) {
    const constants = { ...scene.constants, [stage.constants.method]: method.value };
    cache.set(key, await trace.computePipeline(device, pipelineLayout, shader, stageName, constants));
  }
  return cache.get(key);
}

const paddedRow = trace.paddedRow(width);
const countsBuffer = device.createBuffer({ size: paddedRow * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });

// The rays per pixel of the last trace, as the binary prints them.
async function rayStats() {
  const encoder = device.createCommandEncoder();
  encoder.copyTextureToBuffer({ texture: counts }, { buffer: countsBuffer, bytesPerRow: paddedRow }, [width, height]);
  device.queue.submit([encoder.finish()]);
  await countsBuffer.mapAsync(GPUMapMode.READ);
  const words = new Uint32Array(countsBuffer.getMappedRange());
  let total = 0;
  let max = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = words[(y * paddedRow) / 4 + x];
      total += c;
      max = Math.max(max, c);
    }
  }
  countsBuffer.unmap();
  const overran = max >= stage.judge.overrun ? ": a loop ran past its limit and was stopped" : '';
  return `${(total / (width * height)).toFixed(2)} rays per pixel (max ${max})${overran}`;
}

// The check (src/check.rs): the image against the lecture's, at the view it was made at: the
// stage's camera and light, the lecture's method and the scene's depth. Exact where the tests
// found the page identical, else within the tolerance they hold this adapter to.
// Without the snapshot the line says there is no lecture's image to check against, as in the
// window.
const lecture = await (async () => {
  const response = await fetch(scene.check.snapshot);
  if (!response.ok) return null;
  const blob = await response.blob();
  const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const flat = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d');
  flat.drawImage(bitmap, 0, 0);
  return flat.getImageData(0, 0, bitmap.width, bitmap.height).data;
})();
const info = gpu.adapter.info ?? {};
const swiftshader = info.vendor === 'google' && info.architecture === 'swiftshader';
const tolerance = swiftshader ? (scene.check.swiftshader ?? scene.check.other) : scene.check.other;
const atLectureView = (now) =>
  atHome(now) &&
  now.sky === 'sea' &&
  !now.cameraMoved && now.method === 0 && now.depth === scene.depth && now.light.every((v, i) => v === homeLight[i]);
function check(bytes) {
  if (!lecture || lecture.length !== bytes.length) {
    return { passes: false, line: "no lecture's image to check against", bytes: null };
  }
  let differing = 0;
  let largest = 0;
  for (let i = 0; i < bytes.length; i += 4) {
    const most = farthest(bytes, i);
    largest = Math.max(largest, most);
    if (most > limit) differing += 1;
  }
  const passes = tolerance ? differing <= tolerance.pixels && largest <= tolerance.channel : differing === 0;
  const s = differing === 1 ? '' : 's';
  let line = passes ? "matches the lecture's image" : `${differing} pixel${s} differ${s ? '' : 's'} (largest difference ${largest}/255)`;
  if (tolerance && tolerance.pixels === 0 && tolerance.channel === 0) {
    line += ` (exact, as the tests hold ${tolerance.measured_on} to)`;
  } else if (tolerance) {
    line += ` (checked as the tests hold ${tolerance.measured_on} to: at most ${tolerance.pixels} pixels more than ${scene.check.far_off}/255 off, none more than ${tolerance.channel}/255)`;
  }
  return { passes, line, bytes };
}
// As src/check.rs counts them: past the tolerance's largest difference or far_off.
const limit = tolerance ? Math.min(scene.check.far_off, tolerance.channel) : 0;
// The largest channel difference of the pixel at byte `i` from the lecture's (or `from`'s).
function farthest(bytes, i, from = lecture) {
  let most = 0;
  for (let c = 0; c < 4; c++) most = Math.max(most, Math.abs(bytes[i + c] - from[i + c]));
  return most;
}
// The difference view, made only while D shows it: differing pixels magenta over the image
// dimmed to a third.
function differenceView(bytes) {
  const view = new Uint8ClampedArray(bytes.length);
  for (let i = 0; i < bytes.length; i += 4) {
    view.set(farthest(bytes, i) > limit ? [255, 0, 255, 255] : [bytes[i] / 3, bytes[i + 1] / 3, bytes[i + 2] / 3, 255], i);
  }
  return view;
}
const differenceCanvas = $('difference');
differenceCanvas.width = width;
differenceCanvas.height = height;
let showDifference = false;
function showView() {
  const shown = showDifference && !!page.check?.bytes;
  differenceCanvas.hidden = !shown;
  canvas.hidden = shown;
  if (shown) differenceCanvas.getContext('2d').putImageData(new ImageData(differenceView(page.check.bytes), width, height), 0, 0);
}

const pink = { r: stage.pink[0] / 255, g: stage.pink[1] / 255, b: stage.pink[2] / 255, a: stage.pink[3] / 255 };
const page = { frames: 0, ms: [], error: null, rays: '', line: '', traced: null, refetched: common.refetched };

// The pink clear and the trace of the settings `now` and sample `sample`, into `output`.
async function encodeTrace(now, sample = 0) {
  const traced = await pipeline(now);
  writeUniform(now, sample);
  device.queue.writeBuffer(uniformBuffer, 0, uniform);
  const encoder = device.createCommandEncoder({ label: 'frame' });
  encoder
    .beginRenderPass({ label: 'pink clear', colorAttachments: [{ view: output.createView(), clearValue: pink, loadOp: 'clear', storeOp: 'store' }] })
    .end();
  const pass = encoder.beginComputePass({ label: 'ray trace' });
  pass.setPipeline(traced);
  pass.setBindGroup(0, bindGroup);
  // The pixels one workgroup covers: its invocations, each tracing a column of rows.
  const [tx, ty] = stage.tile;
  pass.dispatchWorkgroups(Math.ceil(width / tx), Math.ceil(height / ty));
  pass.end();
  return encoder;
}

// Away from home, what the sliders changed: the pixels that differ from the same view traced at
// home by more than the channel step, said as the window says it.
function movedLine(homeBytes, bytes) {
  let n = 0;
  for (let i = 0; i < bytes.length; i += 4) if (farthest(bytes, i, homeBytes) > P.channel) n += 1;
  const share = ((100 * n) / (width * height)).toFixed(2);
  const s = n === 1 ? '' : 's';
  return `${n} pixel${s} (${share}%) differ${s ? '' : 's'} from far 0, scale 1 by more than ${P.channel}/255`;
}

// The samples of this view so far, as src/progressive.rs's Accumulator: their sum in f32 and
// their mean, rounded to 8 bits, which is written over the traced image and shown.
let mean = null;
class Mean {
  constructor(first) {
    this.sum = Float32Array.from(first);
    this.samples = 1;
  }
  add(bytes) {
    for (let i = 0; i < bytes.length; i++) this.sum[i] += bytes[i];
    this.samples += 1;
  }
  image() {
    const n = Math.fround(this.samples);
    return Uint8Array.from(this.sum, (s) => Math.round(Math.fround(s / n)));
  }
}
const wantsMore = () => mean !== null && mean.samples < converge;
const samplesLine = () => {
  const n = mean?.samples ?? 1;
  return `${n} sample${n === 1 ? '' : 's'}`;
};

// The display pass, showing `output` on the canvas.
function encodeDisplay(encoder) {
  const shown = encoder.beginRenderPass({
    label: 'display',
    colorAttachments: [{ view: (presents ? context.getCurrentTexture() : screen).createView(), loadOp: 'clear', clearValue: { r: 0, g: 0, b: 0, a: 1 }, storeOp: 'store' }],
  });
  shown.setPipeline(display);
  shown.setBindGroup(0, displayGroup);
  shown.draw(3);
  shown.end();
}

// One frame: the pink clear, the trace, the display pass; timed from submit to done. Away from
// home, the same view is traced at home first, to count what moving the scene changed. A
// `fresh` frame is a changed view's first sample; the others add a sample to its mean.
async function frame(fresh) {
  if (!fresh && wantsMore()) return sampleFrame();
  applySky();
  const now = snapshot();
  let homeBytes = null;
  if (!atHome(now)) {
    placed ??= await common.json(`${sceneDir}/placed.json`);
    device.queue.submit([(await encodeTrace({ ...now, far: P.home[0], scale: P.home[1] })).finish()]);
    homeBytes = await pixels(output, frameBuffer);
  }
  const encoder = await encodeTrace(now);
  encodeDisplay(encoder);
  const start = performance.now();
  device.queue.submit([encoder.finish()]);
  await device.queue.onSubmittedWorkDone();
  const ms = performance.now() - start;
  page.frames += 1;
  page.ms.push(ms);
  if (!presents) context.putImageData(new ImageData(new Uint8ClampedArray((await pixels(screen, screenBuffer)).buffer), width, height), 0, 0);
  page.rays = await rayStats();
  page.error = null;
  $('error').textContent = '';
  page.traced = now;
  // The image, read back once for what needs it: the samples' mean, the check, the count.
  const bytes = converge > 1 || atLectureView(now) || homeBytes ? await pixels(output, frameBuffer) : null;
  mean = converge > 1 ? new Mean(bytes) : null;
  const method = stage.methods[now.method].name;
  const depth = stage.has_stack ? ` · depth ${now.depth}` : '';
  const note = presents ? '' : ' · shown through a 2D canvas';
  page.check = atLectureView(now) ? check(bytes) : null;
  let checked = page.check ? page.check.line : "off the lecture's view: R goes back to it, and the check";
  // Once an exercise is started its own check speaks, as in the window under --exercise.
  if (lesson?.started()) checked = `${lesson.exercise.name}: its check's line is the one above the modules`;
  if (homeBytes) checked = `${describePlacement(now)}: ${movedLine(homeBytes, bytes)} (R goes back, and to the check)`;
  showView();
  page.line = `${width}x${height} · ${ms.toFixed(1)} ms · ${page.rays} · ${method} method${depth}${note} · ${checked}`;
  $('status').textContent = `${page.line} · ${samplesLine()}`;
}

// The view's next sample: traced with the sheared camera, added to the mean, and the mean
// shown in place of the traced image.
async function sampleFrame() {
  const now = page.traced;
  device.queue.submit([(await encodeTrace(now, mean.samples)).finish()]);
  mean.add(await pixels(output, frameBuffer));
  device.queue.writeTexture({ texture: output }, mean.image(), { bytesPerRow: width * 4 }, [width, height]);
  const encoder = device.createCommandEncoder({ label: 'display the mean' });
  encodeDisplay(encoder);
  device.queue.submit([encoder.finish()]);
  await device.queue.onSubmittedWorkDone();
  page.frames += 1;
  if (!presents) context.putImageData(new ImageData(new Uint8ClampedArray((await pixels(screen, screenBuffer)).buffer), width, height), 0, 0);
  $('status').textContent = `${page.line} · ${samplesLine()}`;
}

// Frames are traced one at a time: when something changed, and while nothing changes, until
// the view holds `converge` samples. A failed compile leaves the last image on the canvas and
// says why.
let dirty = false;
let running = null;
function request() {
  dirty = true;
  if (!running) running = loop();
  return running;
}
async function loop() {
  while (dirty || wantsMore()) {
    const fresh = dirty;
    dirty = false;
    try {
      await frame(fresh);
    } catch (e) {
      mean = null;
      page.error = e.message;
      $('error').textContent = e instanceof common.CompileError ? e.message : `error: ${e.message}`;
      if (!(e instanceof common.CompileError)) console.error(e);
    }
  }
  running = null;
}

// The controls, as the window's (src/controls.rs).
const o = stage.orbit;
function changed() {
  state.cameraMoved = true;
  request();
}
window.addEventListener('keydown', (e) => {
  // Not while typing in an editor, or while a control has the focus (it takes the arrows).
  const typing = e.target instanceof HTMLTextAreaElement || e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
  if (typing || e.ctrlKey || e.metaKey || e.altKey) return;
  const step = stage.light_step;
  const moves = { ArrowLeft: [0, -step], ArrowRight: [0, step], ArrowUp: [1, step], ArrowDown: [1, -step] };
  if (moves[e.key]) {
    const [axis, by] = moves[e.key];
    state.light[axis] = f32(state.light[axis] + by);
    changed();
  } else if (e.key === 'r' || e.key === 'R') {
    // Back to the lecture's view, as the window's R.
    state.orbit = { yaw: 0, pitch: 0, distance: f32(scene.orbit.distance) };
    state.cameraMoved = false;
    state.light = [...homeLight];
    state.method = 0;
    state.depth = scene.depth;
    [state.far, state.scale] = P.home;
    showPlacement();
    if (state.sky !== 'sea') showSky('sea');
    else request();
  } else if (scene.sky && (e.key === 'l' || e.key === 'L')) {
    showSky(state.sky === 'sea' ? 'labelled' : 'sea');
  } else if (e.key === 'd' || e.key === 'D') {
    showDifference = !showDifference && !!page.check?.bytes;
    if (!page.check) $('error').textContent = 'D shows the difference at the lecture\'s view only: press R';
    showView();
  } else if (placeKeys[e.key]) {
    const [which, by] = placeKeys[e.key];
    const stops = which === 'far' ? P.far : P.scale;
    state[which] = Math.min(stops.length - 1, Math.max(0, state[which] + by));
    showPlacement();
    request();
  } else if (e.key === 'm' || e.key === 'M') {
    state.method = (state.method + 1) % stage.methods.length;
    request();
  } else if (e.key === 's' || e.key === 'S') {
    save();
  } else if (stage.has_stack && (e.key === '[' || e.key === ']')) {
    state.depth = Math.min(stage.max_depth, Math.max(1, state.depth + (e.key === ']' ? 1 : -1)));
    request();
  } else {
    return;
  }
  e.preventDefault();
});
if (scene.sky) {
  $('sky-control').hidden = false;
  $('labelled').addEventListener('change', (e) => {
    e.target.blur();
    showSky(e.target.checked ? 'labelled' : 'sea');
  });
}
// F, N, + and -, as the window's; and the sliders, which step through the same stops.
const placeKeys = { f: ['far', 1], F: ['far', 1], n: ['far', -1], N: ['far', -1], '+': ['scale', 1], '=': ['scale', 1], '-': ['scale', -1], _: ['scale', -1] };
$('placement').hidden = false;
for (const which of ['far', 'scale']) {
  $(which).max = (which === 'far' ? P.far : P.scale).length - 1;
  $(which).addEventListener('input', (e) => {
    state[which] = Number(e.target.value);
    showPlacement();
    request();
  });
  // Once let go, the keys are the page's again.
  $(which).addEventListener('change', (e) => e.target.blur());
}
function showPlacement() {
  $('far').value = state.far;
  $('scale').value = state.scale;
  $('far-value').textContent = P.far[state.far].label;
  $('scale-value').textContent = P.scale[state.scale].label;
}
showPlacement();
// The most samples the image converges to, as the window's --converge.
for (const n of [...new Set([1, 4, 16, stage.samples.length, converge])].sort((a, b) => a - b)) {
  $('converge').append(new Option(String(n), String(n), false, n === converge));
}
$('converge').addEventListener('change', async (e) => {
  e.target.blur();
  // More samples go on from those the image holds; fewer keep it as it is.
  converge = Number(e.target.value);
  while (running) await running;
  if (!mean && page.traced && !page.error && converge > 1) mean = new Mean(await pixels());
  if (!running) running = loop();
});
let dragFrom = null;
canvas.addEventListener('pointerdown', (e) => {
  dragFrom = [e.clientX, e.clientY];
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener('pointerup', () => {
  dragFrom = null;
});
canvas.addEventListener('pointermove', (e) => {
  if (!dragFrom) return;
  // In device pixels, as the window's drag is.
  const [dx, dy] = [(e.clientX - dragFrom[0]) * devicePixelRatio, (e.clientY - dragFrom[1]) * devicePixelRatio];
  dragFrom = [e.clientX, e.clientY];
  state.orbit.yaw = f32(state.orbit.yaw - f32(dx * o.radians_per_pixel));
  state.orbit.pitch = Math.min(o.pitch_limit, Math.max(-o.pitch_limit, f32(state.orbit.pitch - f32(dy * o.radians_per_pixel))));
  changed();
});
canvas.addEventListener(
  'wheel',
  (e) => {
    e.preventDefault();
    // Lines as the window counts them: a line delta as it is, pixels at the window's rate.
    const lines = f32(e.deltaMode === WheelEvent.DOM_DELTA_LINE ? -e.deltaY : (-e.deltaY * devicePixelRatio) / o.pixels_per_line);
    state.orbit.distance = Math.min(scene.orbit.far, Math.max(o.near, f32(state.orbit.distance * f32(f32(o.zoom_per_line) ** lines))));
    changed();
  },
  { passive: false },
);

// The image as RGBA bytes, row by row: what the binary writes to its PNG. Read through
// `buffer`, or one of its own.
const readbackBuffer = () => device.createBuffer({ size: paddedRow * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
const screenBuffer = presents ? null : readbackBuffer();
const frameBuffer = readbackBuffer();
function pixels(texture = output, buffer = null) {
  return trace.readTexture(device, texture, width, height, buffer);
}

// S: the image as a PNG download, as the window saves it.
async function save() {
  const bytes = await pixels();
  const flat = document.createElement('canvas');
  flat.width = width;
  flat.height = height;
  flat.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), width, height), 0, 0);
  const link = document.createElement('a');
  link.download = sceneName === stage.scenes[0].name ? `${stageName}.png` : `${stageName}-${sceneName}.png`;
  link.href = flat.toDataURL('image/png');
  link.click();
}

common.moduleEditors($('modules'), stage.modules, stage.added, sources, (name, edited) => {
  sources.set(name, edited);
  pipelines = new Map();
  request();
  // Kept and checked only once the exercise is started: other edits go with a reload.
  lesson?.edited(name, edited);
});

// A text into a module's editor, traced: the exercise's starting point, and back.
function setModule(name, text) {
  const area = document.querySelector(`textarea[data-module="${name}"]`);
  area.value = text;
  area.closest('details').open = true;
  sources.set(name, text);
  pipelines = new Map();
  return request();
}
lesson?.start(device, setModule);

// For the tests, through the DevTools protocol: wait for the frames asked for, read back.
window.raystages = {
  page,
  idle: async () => {
    while (running) await running;
    return page.frames;
  },
  pixels: async () => common.base64(await pixels()),
  // What the canvas shows, where it is a 2D one: the display pass's output.
  shown: () => (presents ? null : common.base64(new Uint8Array(context.getImageData(0, 0, width, height).data.buffer))),
  // The uniform of the last frame traced, for comparing the controls with the window's.
  uniform: () => common.base64(uniform),
  // The WGSL of the last frame traced.
  source: () => composed(page.traced?.depth, page.traced ?? state).source,
  state: () => ({ ...state, orbit: { ...state.orbit } }),
  // How many samples the image shown holds.
  samples: () => mean?.samples ?? 1,
  // The exercise's check (lesson.js).
  exercise: lesson?.api() ?? null,
  // The check's line after the last frame, and whether the difference view is shown.
  check: () => ({ line: page.check?.line ?? null, passes: page.check?.passes ?? null, difference: !differenceCanvas.hidden }),
  // Renders `n` more frames of the same image and gives their times, for the speed table.
  time: async (n) => {
    const from = page.ms.length;
    for (let i = 0; i < n; i++) await request();
    return page.ms.slice(from);
  },
};
step('tracing the first frame');
await request();
step('ready');
document.body.dataset.ready = 'yes';
