// The window's display pass on the page (shaders/display.wgsl): one triangle over the canvas,
// showing the traced image texel for texel; the check's difference view in its place while D
// shows it; and S's PNG.

import * as common from './common.js';
import { readTexture, readbackBuffer } from './tracer.js';

export class Display {
  // The display of `image` (the tracer's output) on `canvas`, with `difference`, the canvas of
  // the difference view, beside it; `source` is display.wgsl.
  static async create(device, canvas, difference, image, source) {
    const shown = new Display(device, canvas, difference, image);
    const module = await common.shaderModule(device, common.compose('', [['display', source]]), 'display');
    shown.pipeline = await device.createRenderPipelineAsync({
      label: 'display',
      layout: 'auto',
      vertex: { module, entryPoint: 'vs_main' },
      fragment: { module, entryPoint: 'fs_main', targets: [{ format: shown.format }] },
    });
    shown.group = device.createBindGroup({
      layout: shown.pipeline.getBindGroupLayout(0),
      entries: [{ binding: 0, resource: image.createView() }],
    });
    return shown;
  }

  // The display pass draws into the canvas where the browser can present WebGPU; elsewhere
  // (headless Chromium without a GPU) into a texture of its own, copied to a 2D canvas.
  constructor(device, canvas, difference, image) {
    const { width, height } = image;
    Object.assign(this, { device, canvas, difference, width, height });
    for (const c of [canvas, difference]) [c.width, c.height] = [width, height];
    this.presents = common.canvasPresents();
    this.context = canvas.getContext(this.presents ? 'webgpu' : '2d');
    this.format = this.presents ? navigator.gpu.getPreferredCanvasFormat() : 'rgba8unorm';
    if (this.presents) {
      this.context.configure({ device, format: this.format, alphaMode: 'opaque' });
    } else {
      const usage = GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC;
      this.screen = device.createTexture({ label: 'screen', size: [width, height], format: this.format, usage });
      this.screenBuffer = readbackBuffer(device, width, height);
    }
  }

  // The display pass, showing the image.
  encode(encoder) {
    const view = (this.presents ? this.context.getCurrentTexture() : this.screen).createView();
    const pass = encoder.beginRenderPass({
      label: 'display',
      colorAttachments: [{ view, loadOp: 'clear', clearValue: { r: 0, g: 0, b: 0, a: 1 }, storeOp: 'store' }],
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, this.group);
    pass.draw(3);
    pass.end();
  }

  // Where the canvas is a 2D one: the display pass's output, copied onto it.
  async copyToCanvas() {
    if (this.presents) return;
    const bytes = await readTexture(this.device, this.screen, this.width, this.height, this.screenBuffer);
    this.context.putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), this.width, this.height), 0, 0);
  }

  // What the canvas shows, where it is a 2D one, as base64 RGBA; else null.
  shown() {
    if (this.presents) return null;
    return common.base64(new Uint8Array(this.context.getImageData(0, 0, this.width, this.height).data.buffer));
  }

  // Shows `view`, RGBA bytes (the check's difference view), in place of the image; the image
  // again where null.
  showInstead(view) {
    this.difference.hidden = !view;
    this.canvas.hidden = !!view;
    if (view) this.difference.getContext('2d').putImageData(new ImageData(view, this.width, this.height), 0, 0);
  }

  showsDifference() {
    return !this.difference.hidden;
  }
}

// S: `bytes`, a `width` x `height` RGBA image, as a PNG download named `name`, as the window
// saves it.
export function savePng(bytes, width, height, name) {
  const flat = document.createElement('canvas');
  flat.width = width;
  flat.height = height;
  flat.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(bytes.buffer), width, height), 0, 0);
  const link = document.createElement('a');
  link.download = name;
  link.href = flat.toDataURL('image/png');
  link.click();
}
