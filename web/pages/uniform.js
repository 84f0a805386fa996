// The page's settings and the scene uniform they write: the framework's bytes (uniform.bin) with
// the camera, light and depth set at the offsets it exported, as src/tracer/ fills them, and the
// scene put where the far and scale sliders say, as src/placement.rs puts it.

import { countDiffering } from './check.js';

export const f32 = Math.fround;

// Whether the sliders of `now` are at home, far 0 and scale 1; `P` is the scene's placement.
export const atHome = (P, now) => now.far === P.home[0] && now.scale === P.home[1];
export const describePlacement = (P, now) => `far ${P.far[now.far].label}, scale ${P.scale[now.scale].label}`;

// A point of the scene at home where the sliders put it, as Scene::placed does: in f64 from the
// f32 the shader would have, then rounded to f32 once.
function place(P, p, now) {
  if (atHome(P, now)) return p;
  const [c, s, o] = [P.centre, P.scale[now.scale].value, P.far[now.far].offset];
  return p.map((v, k) => f32(c[k] + (f32(v) - c[k]) * s + o[k]));
}

// Away from home, what the sliders changed: the pixels of `bytes` that differ from `homeBytes`,
// the same view traced at home, by more than the channel step, said as the window says it; under
// the robust method, with what the lecture's moved (`lectureMoved`) beside it.
export function movedLine(P, homeBytes, bytes, lectureMoved = null) {
  const n = countDiffering(bytes, homeBytes, P.channel).pixels;
  const share = ((100 * n) / (bytes.length / 4)).toFixed(2);
  const s = n === 1 ? '' : 's';
  const methods = lectureMoved === null ? '' : `; robust: ${n} pixels moved, lecture: ${lectureMoved}`;
  return `${n} pixel${s} (${share}%) differ${s ? '' : 's'} from far 0, scale 1 by more than ${P.channel}/255${methods}`;
}

// The settings of the lecture's view, which the check compares and R goes back to: the stage's
// camera and light (`homeLight`), the lecture's method and the scene's depth, at home.
export function lectureView(scene, homeLight) {
  const [far, scale] = scene.placement.home;
  return { cameraMoved: false, method: 0, depth: scene.depth, orbit: { yaw: 0, pitch: 0, distance: f32(scene.orbit.distance) }, light: [...homeLight], far, scale };
}

// Whether the settings `now` are the lecture's view, under the sea's sky.
export function atLectureView(scene, homeLight, now) {
  const still = !now.cameraMoved && now.method === 0 && now.depth === scene.depth && now.light.every((v, i) => v === homeLight[i]);
  return atHome(scene.placement, now) && now.sky === 'sea' && still;
}

// The settings as they are now: a frame traces these, whatever a key changes meanwhile.
export const settingsNow = (state) => ({ ...state, orbit: { ...state.orbit }, light: [...state.light] });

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

// The uniform's bytes for a stage's scene, from `home`, the bytes the framework exported.
export class SceneUniform {
  constructor(stage, scene, home) {
    Object.assign(this, { stage, scene, home });
    this.bytes = home.slice();
    this.view = new DataView(this.bytes.buffer);
    this.homeLight = this.vec3(this.at('light.position'));
  }

  at(path) {
    return this.stage.fields[path].offset;
  }

  vec3(at) {
    return [0, 1, 2].map((i) => this.view.getFloat32(at + 4 * i, true));
  }

  setVec3(at, v) {
    v.forEach((x, i) => this.view.setFloat32(at + 4 * i, x, true));
  }

  // The bytes for the settings `now`, for its sample `sample` (0: the lecture's ray through
  // each pixel's corner); the robust method's with the camera and light less `anchor`, the
  // scene's centre, in f64 and rounded once, as Scene::about_centre moves them.
  write(now, sample = 0, anchor = null) {
    const centred = (p) => (anchor ? p.map((v, k) => f32(v - anchor[k])) : p);
    const P = this.scene.placement;
    const camera = this.at('camera.world_from_camera');
    if (now.cameraMoved) {
      orbitCamera(now.orbit).forEach((v, i) => this.view.setFloat32(camera + 4 * i, v, true));
    } else {
      this.bytes.set(this.home.subarray(camera, camera + 64), camera);
    }
    const eye = camera + 48;
    this.setVec3(eye, centred(place(P, this.vec3(eye), now)));
    // A later sample: the image plane slid by the sample's offset, as src/progressive.rs shears
    // the camera (its third column plus the first two, scaled).
    const [dx, dy] = this.stage.samples[sample];
    if (sample > 0) {
      const [x, y, z] = [0, 1, 2].map((c) => this.vec3(camera + 16 * c));
      const { height } = this.scene;
      const [a, b] = [f32((-2 * dx) / height), f32((-2 * dy) / height)];
      this.setVec3(camera + 32, [0, 1, 2].map((i) => f32(f32(f32(a * x[i]) + f32(b * y[i])) + z[i])));
    }
    this.setVec3(this.at('light.position'), centred(place(P, now.light, now)));
    this.view.setUint32(this.at('params.max_depth'), now.depth, true);
  }
}
