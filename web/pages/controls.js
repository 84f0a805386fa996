// The window's controls on the page, as src/controls.rs has them: the keys by the map the
// framework exported (`stage.actions`, from `controls::action`), each doing what the window's
// does; the mouse's orbit and zoom; and the scene menu, sliders, sky box and converge menu.

import * as common from './common.js';
import { f32, lectureView } from './uniform.js';

const { $ } = common;

// The scene menu, which opens the page again at the scene chosen.
export function sceneMenu(stage, sceneName) {
  for (const s of stage.scenes) {
    $('scene').append(new Option(`${s.name}: ${s.about}`, s.name, false, s.name === sceneName));
  }
  $('scene').hidden = stage.scenes.length < 2;
  $('scene').addEventListener('change', (e) => {
    location.search = `?scene=${encodeURIComponent(e.target.value)}`;
  });
}

// The key table, as `--help` lists it, but for Esc: a page does not quit.
export function keyTable(stage) {
  for (const [keys, does] of stage.keys.filter(([k]) => k !== 'Esc')) {
    const row = document.createElement('tr');
    row.innerHTML = `<th></th><td></td>`;
    row.children[0].textContent = keys;
    row.children[1].textContent = does;
    $('keys').append(row);
  }
}

// The far and scale sliders at the stops of `state`, with their labels.
export function showPlacement(P, state) {
  $('far').value = state.far;
  $('scale').value = state.scale;
  $('far-value').textContent = P.far[state.far].label;
  $('scale-value').textContent = P.scale[state.scale].label;
}

// Listens to the keys, the mouse and the controls, which change `state` (the settings; the
// light at home is `homeLight`) and ask `page` for what follows: `request()` a frame,
// `showSky(which)`, `save()`, `toggleDifference()` and `convergeTo(n)` samples, at first
// `converging`.
export function listen({ stage, scene, state, homeLight, converging }, page) {
  const P = scene.placement;
  const orbit = stage.orbit;
  const placed = () => showPlacement(P, state);
  const moved = () => {
    state.cameraMoved = true;
    page.request();
  };
  // What each action does, as in the window's event loop (src/window/); false for nothing.
  const does = {
    Save: () => page.save(),
    ResetView: () => {
      Object.assign(state, lectureView(scene, homeLight));
      placed();
      if (state.sky !== 'sea') page.showSky('sea');
      else page.request();
    },
    ToggleDifference: () => page.toggleDifference(),
    ToggleMethod: () => {
      state.method = (state.method + 1) % stage.methods.length;
      page.request();
    },
    Place: ({ slider, by }) => {
      state[slider] = Math.min(P[slider].length - 1, Math.max(0, state[slider] + by));
      placed();
      page.request();
    },
    ToggleSky: () => {
      if (!scene.sky) return false;
      page.showSky(state.sky === 'sea' ? 'labelled' : 'sea');
    },
    MoveLight: ({ by }) => {
      state.light = state.light.map((v, k) => f32(v + by[k]));
      moved();
    },
    Depth: ({ by }) => {
      state.depth = Math.min(stage.max_depth, Math.max(1, state.depth + by));
      page.request();
    },
  };
  window.addEventListener('keydown', (e) => {
    const action = common.forThePage(e) ? stage.actions[e.key] : undefined;
    const act = action && does[action.name];
    if (!act || act(action) === false) return;
    e.preventDefault();
  });

  if (scene.sky) {
    $('sky-control').hidden = false;
    $('labelled').addEventListener('change', (e) => {
      e.target.blur();
      page.showSky(e.target.checked ? 'labelled' : 'sea');
    });
  }
  // The sliders step through the stops the keys step through.
  $('placement').hidden = false;
  for (const slider of ['far', 'scale']) {
    $(slider).max = P[slider].length - 1;
    $(slider).addEventListener('input', (e) => {
      state[slider] = Number(e.target.value);
      placed();
      page.request();
    });
    // Once let go, the keys are the page's again.
    $(slider).addEventListener('change', (e) => e.target.blur());
  }
  placed();
  for (const n of [...new Set([1, 4, 16, stage.samples.length, converging])].sort((a, b) => a - b)) {
    $('converge').append(new Option(String(n), String(n), false, n === converging));
  }
  $('converge').addEventListener('change', (e) => {
    e.target.blur();
    page.convergeTo(Number(e.target.value));
  });

  const canvas = $('image');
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
    state.orbit.yaw = f32(state.orbit.yaw - f32(dx * orbit.radians_per_pixel));
    state.orbit.pitch = Math.min(orbit.pitch_limit, Math.max(-orbit.pitch_limit, f32(state.orbit.pitch - f32(dy * orbit.radians_per_pixel))));
    moved();
  });
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      // Lines as the window counts them: a line delta as it is, pixels at the window's rate.
      const lines = f32(e.deltaMode === WheelEvent.DOM_DELTA_LINE ? -e.deltaY : (-e.deltaY * devicePixelRatio) / orbit.pixels_per_line);
      state.orbit.distance = Math.min(scene.orbit.far, Math.max(orbit.near, f32(state.orbit.distance * f32(f32(orbit.zoom_per_line) ** lines))));
      moved();
    },
    { passive: false },
  );
}
