// The check against the lecture's image, as src/check.rs makes it: at the snapshot's view, under
// the tolerance the framework exported for this adapter. The sliders' line and the judge count
// pixels with it too.

// The largest channel difference of the pixel at byte `i` of `a` from `b`'s.
export function farthest(a, b, i) {
  let most = 0;
  for (let c = 0; c < 4; c++) most = Math.max(most, Math.abs(a[i + c] - b[i + c]));
  return most;
}

// How many pixels of `a` (RGBA bytes) differ from `b`'s by more than `past` in a channel, and
// the largest channel difference of any.
export function countDiffering(a, b, past) {
  let pixels = 0;
  let largest = 0;
  for (let i = 0; i < a.length; i += 4) {
    const most = farthest(a, b, i);
    largest = Math.max(largest, most);
    if (most > past) pixels += 1;
  }
  return { pixels, largest };
}

// The snapshot at `path` as RGBA bytes, as it is, with no colour management; null where the
// site has none, so that the line can say so, as the window's does.
export async function lectureImage(path) {
  const response = await fetch(path);
  if (!response.ok) return null;
  const blob = await response.blob();
  const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const flat = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d');
  flat.drawImage(bitmap, 0, 0);
  return flat.getImageData(0, 0, bitmap.width, bitmap.height).data;
}

// The tolerance of the scene's `check` for `adapter`: SwiftShader's where the tests measured
// it, else the first guess for an adapter the course has not measured.
export function toleranceOf(adapter, check) {
  const info = adapter.info ?? {};
  const swiftshader = info.vendor === 'google' && info.architecture === 'swiftshader';
  return swiftshader ? (check.swiftshader ?? check.other) : check.other;
}

// The check of images against `lecture` under `tolerance` (null for exact); `farOff` is the
// channel difference the line names.
export class Checker {
  constructor(lecture, tolerance, farOff) {
    Object.assign(this, { lecture, tolerance, farOff });
    // The channel difference past which a pixel counts as differing, as src/check.rs has it.
    this.limit = tolerance?.limit ?? 0;
  }

  // Whether `bytes` is the lecture's image, and the line that says so, as Check's Display; the
  // bytes are kept for the difference view.
  check(bytes) {
    const { lecture, tolerance } = this;
    if (!lecture || lecture.length !== bytes.length) {
      return { passes: false, line: "no lecture's image to check against", bytes: null };
    }
    const { pixels, largest } = countDiffering(bytes, lecture, this.limit);
    const passes = tolerance ? pixels <= tolerance.pixels && largest <= tolerance.channel : pixels === 0;
    const s = pixels === 1 ? '' : 's';
    let line = passes ? "matches the lecture's image" : `${pixels} pixel${s} differ${s ? '' : 's'} (largest difference ${largest}/255)`;
    if (tolerance && tolerance.pixels === 0 && tolerance.channel === 0) {
      line += ` (exact, as the tests hold ${tolerance.measured_on} to)`;
    } else if (tolerance) {
      line += ` (checked as the tests hold ${tolerance.measured_on} to: at most ${tolerance.pixels} pixels more than ${this.farOff}/255 off, none more than ${tolerance.channel}/255)`;
    }
    return { passes, line, bytes };
  }

  // The difference view, made only while D shows it: differing pixels magenta over the image
  // dimmed to a third.
  differenceView(bytes) {
    const view = new Uint8ClampedArray(bytes.length);
    for (let i = 0; i < bytes.length; i += 4) {
      view.set(farthest(bytes, this.lecture, i) > this.limit ? [255, 0, 255, 255] : [bytes[i] / 3, bytes[i + 1] / 3, bytes[i + 2] / 3, 255], i);
    }
    return view;
  }
}
