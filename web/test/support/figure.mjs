// A small rigged figure built through the App as the studio builds one: a model with a torso
// (a vertical stroke, no bone) and a two-bone arm (upper arm and forearm strokes, each its own
// part bound to its bone), one instance at the scene's origin, the camera view on at frame 0.
// At rest the camera shows model px as scene px (instance at z = 0, camera at z = -1000).
import { Phase, RecordQueue } from '../../src/records.js';
import { loadCore } from './load_core.mjs';

/// A mouse gesture through `points` ([x, y] CSS px = scene px at the default view).
export function gesture(core, points) {
  const q = new RecordQueue();
  points.forEach(([x, y], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 0, 0, x, y, 0.5, 0, 0, i * 8));
  const [x, y] = points[points.length - 1];
  q.push(Phase.Up, 0, 0, x, y, 0.5, 0, 0, points.length * 8);
  const { data, count } = q.take();
  core.pointer(data, count);
  core.frame();
}

export const along = (x0, y0, x1, y1, n = 30) =>
  Array.from({ length: n + 1 }, (_, i) => [x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n]);

export const SHOULDER = [200, 120];
export const ELBOW = [300, 120];
export const HAND = [400, 120];

export async function figure() {
  const core = await loadCore();
  const model = core.createModel('figure', false);
  const torso = core.addPart(model, 'torso');
  const upper = core.addPart(model, 'upper arm');
  const fore = core.addPart(model, 'forearm');
  core.setTool('pen');
  core.setCurrentPart(torso);
  gesture(core, along(200, 100, 200, 300));
  core.setCurrentPart(upper);
  gesture(core, along(205, 120, 295, 120));
  core.setCurrentPart(fore);
  gesture(core, along(305, 120, 395, 120));
  const shoulder = core.addBone(model, '', ...SHOULDER, ...ELBOW, 'shoulder');
  const elbow = core.addBone(model, shoulder, 0, 0, ...HAND, 'elbow');
  const bound = [core.bindPart(model, upper, shoulder), core.bindPart(model, fore, elbow)];
  const inst = core.addInstance(model);
  core.setCameraView(true);
  core.goToFrame(0);
  core.frame();
  return { core, model, torso, upper, fore, shoulder, elbow, inst, bound };
}

/// The bone's entry of screenBones.
export const screenBone = (core, inst, boneId) => core.screenBones(inst).find((b) => b.boneId === boneId);
export const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
