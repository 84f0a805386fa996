// The tracer's parts that the stage page and the exercise's check share, as src/tracer/ makes
// them: the bind group's layout at the exported bindings, a compute pipeline from a composed
// shader (a mistake thrown as a CompileError that names module and line), reading a texture
// back, and a tracer of one setup at a time (its own images, layers and uniform) for the check.

import * as common from './common.js';

// The layout of the tracer's bind group (src/tracer/pipelines.rs), at the bindings `b`.
export function bindLayout(device, b) {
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
export const sampler = (device) =>
  device.createSampler({ label: 'linear repeat', addressModeU: 'repeat', addressModeV: 'repeat', addressModeW: 'repeat', magFilter: 'linear', minFilter: 'linear' });

// The compute pipeline of `composed` (common.compose's) with `constants`; a shader or pipeline
// that does not compile is thrown as a CompileError.
export async function computePipeline(device, pipelineLayout, composed, label, constants) {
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
export const paddedRow = (width) => Math.ceil((width * 4) / 256) * 256;

// A texture of 4-byte texels as bytes, row by row, read through `buffer` (or one of its own).
export async function readTexture(device, texture, width, height, buffer = null) {
  const row = paddedRow(width);
  const target = buffer ?? device.createBuffer({ size: row * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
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

// The pink clear of `view`, as src/tracer/target.rs's.
export function encodePinkClear(encoder, view, pink) {
  const [r, g, b, a] = pink.map((v) => v / 255);
  encoder.beginRenderPass({ label: 'pink clear', colorAttachments: [{ view, clearValue: { r, g, b, a }, loadOp: 'clear', storeOp: 'store' }] }).end();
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
        readback: this.device.createBuffer({ size: paddedRow(size) * size, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ }),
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
    const b = this.bindings;
    const group = device.createBindGroup({
      label: 'check',
      layout: this.layout,
      entries: [
        { binding: b.output, resource: output.createView() },
        { binding: b.scene, resource: { buffer: this.uniform } },
        { binding: b.textures, resource: layers.createView({ dimension: '2d-array' }) },
        { binding: b.sampler, resource: this.sampler },
        { binding: b.ray_counts, resource: counts.createView() },
      ],
    });
    const encoder = device.createCommandEncoder({ label: setup.name });
    encodePinkClear(encoder, output.createView(), this.pink);
    const pass = encoder.beginComputePass({ label: 'check trace' });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group);
    const [tx, ty] = setup.tile;
    pass.dispatchWorkgroups(Math.ceil(setup.size / tx), Math.ceil(setup.size / ty));
    pass.end();
    device.queue.submit([encoder.finish()]);
    const image = await readTexture(device, output, setup.size, setup.size, readback);
    const rays = { total: 0, max: 0, pixels: setup.size * setup.size };
    if (counted) {
      const words = new Uint32Array((await readTexture(device, counts, setup.size, setup.size, readback)).buffer);
      for (const c of words) {
        rays.total += c;
        rays.max = Math.max(rays.max, c);
      }
    }
    return { image, rays };
  }
}
