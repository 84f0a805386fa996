// Stage 1's check, as src/exercise/judge.rs's check_sums: the learner's shader and the course's
// each add the same arrays (the lecture's, or seeded pairs made as src/add.rs's seeded_arrays
// makes them, with src/rng.rs's splitmix64), and the first sum that differs is said.

import * as common from './common.js';
import { verdictLine } from './exercise.js';

// u64s are two u32 halves, high and low; `hi` and `lo` hold the last result, which saves
// making an array for each of the millions of values.
const TWO32 = 2 ** 32;
let hi = 0;
let lo = 0;

// hi:lo = the low 64 bits of ah:al * bh:bl, exactly: the low halves' product from 16-bit
// pieces, the rest modulo 2^32.
function mul64(ah, al, bh, bl) {
  const a1 = al >>> 16;
  const a0 = al & 0xffff;
  const b1 = bl >>> 16;
  const b0 = bl & 0xffff;
  // Below 2^53 each, so exact; `>>> 0` takes one modulo 2^32, and a quotient's whole part.
  const mid = a0 * b1 + a1 * b0;
  const low = a0 * b0 + (mid & 0xffff) * 65536;
  const high = a1 * b1 + ((mid / 65536) >>> 0) + ((low / TWO32) >>> 0);
  hi = (high + Math.imul(ah, bl) + Math.imul(al, bh)) >>> 0;
  lo = low >>> 0;
}

// hi:lo ^= hi:lo >> s, for 0 < s < 32.
function xorShift(s) {
  lo = (lo ^ ((lo >>> s) | (hi << (32 - s)))) >>> 0;
  hi = (hi ^ (hi >>> s)) >>> 0;
}

// splitmix64 (rng::SplitMix64 and rng::mix64): the next u64 after `state`, [high, low], which
// it advances, into hi:lo.
function nextU64(state) {
  const low = state[1] + 0x7f4a7c15;
  state[0] = (state[0] + 0x9e3779b9 + (low >= TWO32 ? 1 : 0)) >>> 0;
  state[1] = low >>> 0;
  hi = state[0];
  lo = state[1];
  xorShift(30);
  mul64(hi, lo, 0xbf58476d, 0x1ce4e5b9);
  xorShift(27);
  mul64(hi, lo, 0x94d049bb, 0x133111eb);
  xorShift(31);
}

// Two arrays of `len` values in -1 000 000..1 000 000 from `seed` (add::seeded_arrays).
export function seededArrays(len, seed) {
  const state = [Math.floor(seed / TWO32), seed % TWO32];
  const m = 2000000;
  const next = () => {
    nextU64(state);
    return (((hi % m) * (TWO32 % m) + (lo % m)) % m) - 1000000;
  };
  const lhs = new Int32Array(len);
  const rhs = new Int32Array(len);
  for (let i = 0; i < len; i++) lhs[i] = next();
  for (let i = 0; i < len; i++) rhs[i] = next();
  return [lhs, rhs];
}

// Workgroups along x and y for `n` elements, `per` to a workgroup, at most `max` along one
// (add::grid).
export function grid(n, per, max) {
  const groups = Math.ceil(n / per);
  const x = Math.max(1, Math.min(groups, max));
  return [x, Math.ceil(groups / x)];
}

// Checks stage 1's exercises on `device`; `stage` is stage 1's stage.json.
export class SumsJudge {
  constructor(device, stage) {
    this.device = device;
    this.stage = stage;
    this.course = new Map();
    this.inputs = new Map();
    this.courseText = null;
  }

  // The arrays of `sums`, made once.
  arrays(sums) {
    if (!this.inputs.has(sums.name)) {
      this.inputs.set(sums.name, sums.len === null ? [Int32Array.from(this.stage.lhs), Int32Array.from(this.stage.rhs)] : seededArrays(sums.len, 1));
    }
    return this.inputs.get(sums.name);
  }

  // `text` as add.wgsl adding `lhs` and `rhs` on the GPU, as Adder::add does.
  async add(text, [lhs, rhs]) {
    const { device } = this;
    const composed = common.compose(this.stage.prelude, [['add', text]]);
    const module = await common.shaderModule(device, composed, 'add');
    const pipeline = await common.inTurn(device, async () => {
      device.pushErrorScope('validation');
      try {
        return await device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main' } });
      } catch (e) {
        throw new common.CompileError(e.message);
      } finally {
        await device.popErrorScope();
      }
    });
    const bytes = lhs.length * 4;
    const input = (data) => {
      const buffer = device.createBuffer({ size: bytes, usage: GPUBufferUsage.STORAGE, mappedAtCreation: true });
      new Int32Array(buffer.getMappedRange()).set(data);
      buffer.unmap();
      return buffer;
    };
    const buffers = [input(lhs), input(rhs), device.createBuffer({ size: bytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC })];
    const readback = device.createBuffer({ size: bytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    try {
      const group = device.createBindGroup({
        layout: pipeline.getBindGroupLayout(0),
        entries: buffers.map((buffer, binding) => ({ binding, resource: { buffer } })),
      });
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, group);
      pass.dispatchWorkgroups(...grid(lhs.length, this.stage.workgroup, device.limits.maxComputeWorkgroupsPerDimension));
      pass.end();
      encoder.copyBufferToBuffer(buffers[2], 0, readback, 0, bytes);
      device.queue.submit([encoder.finish()]);
      await readback.mapAsync(GPUMapMode.READ);
      const sum = new Int32Array(readback.getMappedRange().slice(0));
      readback.unmap();
      return sum;
    } finally {
      [...buffers, readback].forEach((b) => b.destroy());
    }
  }

  // Checks `text` as the learner's add.wgsl of `exercise`, in each of its arrays in turn.
  async check(exercise, text, onSetup = () => {}) {
    this.courseText ??= await common.text(`shaders/${exercise.module}.wgsl`);
    const verdict = { exercise: exercise.name, outcome: { kind: 'passed' }, matched: [] };
    for (const [index, sums] of exercise.sums.entries()) {
      onSetup(sums.name, index, exercise.sums.length);
      const arrays = this.arrays(sums);
      if (!this.course.has(sums.name)) this.course.set(sums.name, await this.add(this.courseText, arrays));
      const course = this.course.get(sums.name);
      let got;
      try {
        got = await this.add(text, arrays);
      } catch (e) {
        if (!(e instanceof common.CompileError)) throw e;
        verdict.outcome = { kind: 'does_not_compile', reason: e.message.split('\n')[0] };
        break;
      }
      let wrong = 0;
      let first = -1;
      for (let i = 0; i < course.length; i++) {
        if (course[i] === got[i]) continue;
        wrong += 1;
        if (first < 0) first = i;
      }
      if (wrong > 0) {
        verdict.outcome = { kind: 'sums_differ', setup: sums.name, wrong, of: course.length, first: [first, course[first], got[first]] };
        break;
      }
      verdict.matched.push(sums.name);
    }
    verdict.line = verdictLine(verdict);
    return verdict;
  }
}
