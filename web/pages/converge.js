// The samples a view converges to while nothing changes, as the window's --converge: each frame
// after a view's first traces the next sample, and the page shows their mean.

// The samples of a view so far, as src/progressive.rs's Accumulator: their sum in f32 and
// their mean, rounded to 8 bits, which is written over the traced image and shown.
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

// The most samples a view converges to (`target`), and the mean of those it holds, while it
// holds more than one.
export class Converge {
  constructor(target) {
    this.target = target;
    this.mean = null;
  }

  // A view's first sample, `bytes`: the start of its mean, where it converges at all.
  restart(bytes) {
    this.mean = this.target > 1 ? new Mean(bytes) : null;
  }

  // Forgets the mean: after a frame that failed.
  clear() {
    this.mean = null;
  }

  wantsMore() {
    return this.mean !== null && this.mean.samples < this.target;
  }

  // The next sample's bytes, added: the mean to show.
  add(bytes) {
    this.mean.add(bytes);
    return this.mean.image();
  }

  // How many samples the image shown holds.
  samples() {
    return this.mean?.samples ?? 1;
  }

  line() {
    const n = this.samples();
    return `${n} sample${n === 1 ? '' : 's'}`;
  }
}
