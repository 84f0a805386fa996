// Stage 1's page: the lecture's first compute shader adds two arrays, and the sum is read back,
// as `cargo run --release --bin stage1` does. The shader is editable.

import * as common from './common.js';
import { choose } from './lesson.js';

const { $ } = common;
const stage = await common.json('data/stage1/stage.json');
$('image').remove();
$('status').remove();
$('keys').remove();
const sources = await common.moduleTexts(stage.modules);
// The exercise chosen (lesson.js): the learner's text in place of the course's add.wgsl.
const lesson = choose(stage, sources);
common.showHeader(stage, stage.modules.map((m) => `+ ${m}.wgsl`));
const { device } = await common.requestDevice();

const n = stage.lhs.length;
const bytes = n * 4;
const input = (data) => {
  const buffer = device.createBuffer({ size: bytes, usage: GPUBufferUsage.STORAGE, mappedAtCreation: true });
  new Int32Array(buffer.getMappedRange()).set(data);
  buffer.unmap();
  return buffer;
};
const lhs = input(stage.lhs);
const rhs = input(stage.rhs);
const sum = device.createBuffer({ size: bytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
const readback = device.createBuffer({ size: bytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });

// "[10, 12]" as Rust's Debug prints a slice.
const list = (values) => `[${values.join(', ')}]`;
const page = { frames: 0, error: null, ms: [], refetched: common.refetched };

// The shader as edited.
const composed = () => common.compose(stage.prelude, stage.modules.map((name) => [name, sources.get(name)]));

async function run() {
  try {
    const module = await common.shaderModule(device, composed(), 'add');
    device.pushErrorScope('validation');
    let pipeline;
    let group;
    try {
      pipeline = await device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main' } });
      group = device.createBindGroup({
        layout: pipeline.getBindGroupLayout(0),
        entries: [lhs, rhs, sum].map((buffer, binding) => ({ binding, resource: { buffer } })),
      });
    } catch (e) {
      throw new common.CompileError(e.message);
    } finally {
      const error = await device.popErrorScope();
      if (error && pipeline) throw new common.CompileError(error.message);
    }
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginComputePass();
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group);
    pass.dispatchWorkgroups(...stage.grid);
    pass.end();
    encoder.copyBufferToBuffer(sum, 0, readback, 0, bytes);
    const start = performance.now();
    device.queue.submit([encoder.finish()]);
    await readback.mapAsync(GPUMapMode.READ);
    page.ms.push(performance.now() - start);
    const result = Array.from(new Int32Array(readback.getMappedRange().slice(0)));
    readback.unmap();
    $('sum').textContent = `  ${list(stage.lhs)}\n+ ${list(stage.rhs)}\n= ${list(result)}`;
    $('error').textContent = '';
    page.error = null;
    page.frames += 1;
  } catch (e) {
    page.error = e.message;
    $('error').textContent = e.message;
    if (!(e instanceof common.CompileError)) console.error(e);
  }
}

let running = run();
common.moduleEditors($('modules'), stage.modules, stage.modules, sources, (name, edited) => {
  sources.set(name, edited);
  running = running.then(run);
  lesson?.edited(name, edited);
});
// A text into a module's editor, and run: the exercise's starting point, and back.
function setModule(name, text) {
  document.querySelector(`textarea[data-module="${name}"]`).value = text;
  sources.set(name, text);
  running = running.then(run);
  return running;
}
lesson?.start(device, setModule);
window.raystages = {
  page,
  idle: async () => {
    await running;
    return page.frames;
  },
  sum: () => $('sum').textContent,
  exercise: lesson?.api() ?? null,
  source: () => composed().source,
};
await running;
document.body.dataset.ready = 'yes';
