// The tracers, as src/tracer/ makes them: the stage page's, and the exercise check's, which
// traces one exported setup at a time. They share the bind group, the pipelines (a mistake
// thrown as a CompileError that names module and line), the pink clear, dispatch and readback.

import * as common from './common.js';

// The layout of the tracer's bind group (src/tracer/pipelines.rs), at the bindings `b`.
function bindLayout(device, b) {
  return device.createBindGroupLayout({
    label: 'tracer',
    entries: [
      { binding: b.output, visibility: GPUShaderStage.COMPUTE, storageTexture: { access: 'write-only', format: 'rgba8unorm' } },
      { binding: b.scene, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'uniform' } },
      { binding: b.textures, visibility: GPUShaderStage.COMPUTE, texture: { sampleType: 'float', viewDimension: '2d-array' } },
      { binding: b.sampler, visibility: GPUShaderStage.COMPUTE, sampler: { type: 'filtering' } },
      { binding: b.ray_counts, visibility: GPUShaderStage.COMPUTE, storageTexture: { access: 'write-only', format: 'r32uint' } },
    ],
  });
}

// The tracer's sampler: linear, repeating.
const sampler = (device) =>
  device.createSampler({ label: 'linear repeat', addressModeU: 'repeat', addressModeV: 'repeat', addressModeW: 'repeat', magFilter: 'linear', minFilter: 'linear' });

// The compute pipeline of `composed` (common.compose's) with `constants`; a shader or pipeline
// that does not compile is thrown as a CompileError.
async function computePipeline(device, pipelineLayout, composed, label, constants) {
  const module = await common.shaderModule(device, composed, label);
  return common.inTurn(device, async () => {
    device.pushErrorScope('validation');
    let made;
    try {
      made = await device.createComputePipelineAsync({ label, layout: pipelineLayout, compute: { module, entryPoint: 'main', constants } });
    } catch (e) {
      await device.popErrorScope();
      throw new common.CompileError(e.message);
    }
    const error = await device.popErrorScope();
    if (error) throw new common.CompileError(error.message);
    return made;
  });
}

// A row of 4-byte texels, padded as a texture-to-buffer copy needs.
const paddedRow = (width) => Math.ceil((width * 4) / 256) * 256;

// A buffer to read a `width` x `height` texture of 4-byte texels back through.
export const readbackBuffer = (device, width, height) =>
  device.createBuffer({ size: paddedRow(width) * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });

// A texture of 4-byte texels as bytes, row by row, read through `buffer` (or one of its own).
export async function readTexture(device, texture, width, height, buffer = null) {
  const row = paddedRow(width);
  const target = buffer ?? readbackBuffer(device, width, height);
  try {
    const encoder = device.createCommandEncoder();
    encoder.copyTextureToBuffer({ texture }, { buffer: target, bytesPerRow: row }, [width, height]);
    device.queue.submit([encoder.finish()]);
    await target.mapAsync(GPUMapMode.READ);
    const padded = new Uint8Array(target.getMappedRange());
    const bytes = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) bytes.set(padded.subarray(y * row, y * row + width * 4), y * width * 4);
    target.unmap();
    return bytes;
  } finally {
    if (buffer === null) target.destroy();
  }
}

// The tracer's bind group at the bindings `b`, over the textures and buffer given.
function bindGroup(device, label, layout, b, { output, uniform, layers, linear, counts }) {
  return device.createBindGroup({
    label,
    layout,
    entries: [
      { binding: b.output, resource: output.createView() },
      { binding: b.scene, resource: { buffer: uniform } },
      { binding: b.textures, resource: layers.createView({ dimension: '2d-array' }) },
      { binding: b.sampler, resource: linear },
      { binding: b.ray_counts, resource: counts.createView() },
    ],
  });
}

// The pink clear of `view`, as src/tracer/target.rs's.
function encodePinkClear(encoder, view, pink) {
  const [r, g, b, a] = pink.map((v) => v / 255);
  encoder.beginRenderPass({ label: 'pink clear', colorAttachments: [{ view, clearValue: { r, g, b, a }, loadOp: 'clear', storeOp: 'store' }] }).end();
}

// The trace of a `width` x `height` image: the workgroups that cover it, each `tile` pixels (its
// invocations, each tracing a column of rows).
function encodeTrace(encoder, label, pipeline, group, [tx, ty], width, height) {
  const pass = encoder.beginComputePass({ label });
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, group);
  pass.dispatchWorkgroups(Math.ceil(width / tx), Math.ceil(height / ty));
  pass.end();
}

// The rays in the ray counts' bytes (r32uint texels): in all, and the most in one pixel.
function countRays(bytes) {
  let total = 0;
  let max = 0;
  for (const c of new Uint32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4)) {
    total += c;
    max = Math.max(max, c);
  }
  return { total, max };
}

// The stage page's tracer: the image it traces into and shows, the rays per pixel, the scene's
// layers and uniform, and its pipelines by method and source, until an edit.
export class StageTracer {
  constructor(device, stage, scene) {
    const { width, height } = scene;
    Object.assign(this, { device, stage, scene, width, height });
    const layout = bindLayout(device, stage.bindings);
    this.pipelineLayout = device.createPipelineLayout({ label: 'tracer', bindGroupLayouts: [layout] });
    this.uniform = device.createBuffer({ label: 'scene', size: stage.uniform_size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const texture = GPUTextureUsage;
    this.output = device.createTexture({
      label: 'ray traced image',
      size: [width, height],
      format: 'rgba8unorm',
      usage: texture.STORAGE_BINDING | texture.RENDER_ATTACHMENT | texture.TEXTURE_BINDING | texture.COPY_SRC | texture.COPY_DST,
    });
    this.counts = device.createTexture({ label: 'rays per pixel', size: [width, height], format: 'r32uint', usage: texture.STORAGE_BINDING | texture.COPY_SRC });
    this.layerSize = scene.layer_size;
    const [layerWidth, layerHeight] = this.layerSize;
    const layerUsage = texture.TEXTURE_BINDING | texture.COPY_DST | texture.RENDER_ATTACHMENT;
    this.layers = device.createTexture({ label: 'textures', size: [layerWidth, layerHeight, scene.layers.length], format: 'rgba8unorm', usage: layerUsage });
    const textures = { output: this.output, uniform: this.uniform, layers: this.layers, linear: sampler(device), counts: this.counts };
    this.group = bindGroup(device, 'tracer', layout, stage.bindings, textures);
    this.frameBuffer = readbackBuffer(device, width, height);
    this.countsBuffer = readbackBuffer(device, width, height);
    this.pipelines = new Map();
  }

  // A layer's image file as RGBA bytes, checked to be the layers' size.
  decodeLayer(path) {
    return common.decodePng(path, ...this.layerSize);
  }

  writeLayer(z, rgba) {
    const [layerWidth, layerHeight] = this.layerSize;
    this.device.queue.writeTexture({ texture: this.layers, origin: [0, 0, z] }, rgba, { bytesPerRow: layerWidth * 4 }, [layerWidth, layerHeight]);
  }

  // The scene's layers, from the folder `dir`, each written as it is decoded.
  loadLayers(dir) {
    return Promise.all(this.scene.layers.map(async (file, z) => this.writeLayer(z, await this.decodeLayer(`${dir}/${file}`))));
  }

  // The pipeline of `composed` with `method`. Kept until an edit (`edited`), which starts a new
  // cache: a pipeline compiled from the old text meanwhile does not enter it.
  async pipeline(composed, method) {
    const cache = this.pipelines;
    const key = `${method.name}\n${composed.source}`;
    if (!cache.has(key)) {
      const constants = { ...this.scene.constants, [this.stage.constants.method]: method.value };
      cache.set(key, await computePipeline(this.device, this.pipelineLayout, composed, this.stage.name, constants));
    }
    return cache.get(key);
  }

  edited() {
    this.pipelines = new Map();
  }

  // The pink clear and the trace with `pipeline` of the uniform's `bytes`, into the image.
  encode(pipeline, bytes) {
    this.device.queue.writeBuffer(this.uniform, 0, bytes);
    const encoder = this.device.createCommandEncoder({ label: 'frame' });
    encodePinkClear(encoder, this.output.createView(), this.stage.pink);
    encodeTrace(encoder, 'ray trace', pipeline, this.group, this.stage.tile, this.width, this.height);
    return encoder;
  }

  // The image as RGBA bytes, row by row: what the binary writes to its PNG. Read through the
  // frames' buffer `ofTheFrame`, else one of its own, so that a test's read waits on no frame.
  image(ofTheFrame = false) {
    return readTexture(this.device, this.output, this.width, this.height, ofTheFrame ? this.frameBuffer : null);
  }

  // RGBA bytes (the samples' mean) over the image.
  writeImage(bytes) {
    this.device.queue.writeTexture({ texture: this.output }, bytes, { bytesPerRow: this.width * 4 }, [this.width, this.height]);
  }

  // The rays per pixel of the last trace, as the binary prints them.
  async rayStats() {
    const { total, max } = countRays(await readTexture(this.device, this.counts, this.width, this.height, this.countsBuffer));
    const overran = max >= this.stage.judge.overrun ? ': a loop ran past its limit and was stopped' : '';
    return `${(total / (this.width * this.height)).toFixed(2)} rays per pixel (max ${max})${overran}`;
  }
}

// Traces the exercises' setups (an exported setup: its prelude, uniform, constants, layers,
// size and tile), each into images of its size, keeping the pipelines, layers and images.
export class SetupTracer {
  constructor(device, bindings, pink) {
    this.device = device;
    this.bindings = bindings;
    this.pink = pink;
    this.layout = bindLayout(device, bindings);
    this.pipelineLayout = device.createPipelineLayout({ label: 'check', bindGroupLayouts: [this.layout] });
    this.sampler = sampler(device);
    this.pipelines = new Map();
    this.targets = new Map();
    this.layers = new Map();
    this.uniform = null;
  }

  // The pipeline of `composed` with `constants`, compiled once.
  async pipeline(composed, constants, label) {
    const key = `${JSON.stringify(constants)}\n${composed.source}`;
    if (!this.pipelines.has(key)) {
      // Kept as a promise, so that a second ask while it compiles waits on the same; a failed
      // one is forgotten.
      const made = computePipeline(this.device, this.pipelineLayout, composed, label, constants);
      this.pipelines.set(key, made);
      made.catch(() => this.pipelines.delete(key));
    }
    return this.pipelines.get(key);
  }

  // The texture array of the files `paths`, each `size` x `size`, decoded once.
  async layerTexture(paths, size) {
    const key = paths.join('\n');
    if (!this.layers.has(key)) {
      const texture = this.device.createTexture({
        label: 'check textures',
        size: [size, size, paths.length],
        format: 'rgba8unorm',
        usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST,
      });
      const filled = Promise.all(
        paths.map(async (path, z) => {
          const rgba = await common.decodePng(path, size, size);
          this.device.queue.writeTexture({ texture, origin: [0, 0, z] }, rgba, { bytesPerRow: size * 4 }, [size, size]);
        }),
      ).then(() => texture);
      this.layers.set(key, filled);
      filled.catch(() => this.layers.delete(key));
    }
    return this.layers.get(key);
  }

  // The image, the ray counts and their readback buffer for `size` x `size`.
  target(size) {
    if (!this.targets.has(size)) {
      const usage = GPUTextureUsage.STORAGE_BINDING | GPUTextureUsage.COPY_SRC;
      this.targets.set(size, {
        output: this.device.createTexture({ label: 'check image', size: [size, size], format: 'rgba8unorm', usage: usage | GPUTextureUsage.RENDER_ATTACHMENT }),
        counts: this.device.createTexture({ label: 'check ray counts', size: [size, size], format: 'r32uint', usage }),
        readback: readbackBuffer(this.device, size, size),
      });
    }
    return this.targets.get(size);
  }

  // Traces `setup` with the shader `composed`: its image (RGBA bytes, row by row), and where
  // `counted` its rays as RayStats counts them: in all, the most in one pixel, and the pixels.
  async trace(setup, composed, label, counted = false) {
    const { device } = this;
    const pipeline = await this.pipeline(composed, setup.constants, label);
    const layers = await this.layerTexture(setup.layers, setup.layer_size);
    const uniform = Uint8Array.from(setup.uniform);
    if (this.uniform?.size !== uniform.length) {
      this.uniform?.destroy();
      this.uniform = device.createBuffer({ label: 'check scene', size: uniform.length, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    }
    device.queue.writeBuffer(this.uniform, 0, uniform);
    const { output, counts, readback } = this.target(setup.size);
    const textures = { output, uniform: this.uniform, layers, linear: this.sampler, counts };
    const group = bindGroup(device, 'check', this.layout, this.bindings, textures);
    const encoder = device.createCommandEncoder({ label: setup.name });
    encodePinkClear(encoder, output.createView(), this.pink);
    encodeTrace(encoder, 'check trace', pipeline, group, setup.tile, setup.size, setup.size);
    device.queue.submit([encoder.finish()]);
    const image = await readTexture(device, output, setup.size, setup.size, readback);
    const rays = { total: 0, max: 0, pixels: setup.size * setup.size };
    if (counted) Object.assign(rays, countRays(await readTexture(device, counts, setup.size, setup.size, readback)));
    return { image, rays };
  }
}
