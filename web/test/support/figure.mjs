// A small rigged figure built through the Studio as the page builds one: a model with a torso
// (a vertical stroke, no bone) and a two-bone arm (upper arm and forearm strokes, each its own
// part bound to its bone), one instance at the scene's origin, the camera view on at frame 0.
// At rest the camera shows model px as scene px (instance at z = 0, camera at z = -1000).
import { Phase, RecordQueue } from '../../src/records.js';
import { loadCore } from './load_core.mjs';
import { ok } from './results.mjs';

/// A mouse gesture through `points` ([x, y] CSS px = scene px at the default view); the core's
/// result for the records (refused where the paper has no drawing the tool can work on).
export function gesture(core, points) {
  const q = new RecordQueue();
  points.forEach(([x, y], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 0, 0, x, y, 0.5, 0, 0, i * 8));
  const [x, y] = points[points.length - 1];
  q.push(Phase.Up, 0, 0, x, y, 0.5, 0, 0, points.length * 8);
  const { data, count } = q.take();
  const r = core.pointer(data, count);
  core.frame();
  return r;
}

export const along = (x0, y0, x1, y1, n = 30) =>
  Array.from({ length: n + 1 }, (_, i) => [x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n]);

export const SHOULDER = [200, 120];
export const ELBOW = [300, 120];
export const HAND = [400, 120];

export async function figure() {
  const core = await loadCore();
  const model = ok(core.createModel('figure', false), 'createModel');
  const torso = ok(core.addPart(model, 'torso'), 'addPart torso');
  const upper = ok(core.addPart(model, 'upper arm'), 'addPart upper arm');
  const fore = ok(core.addPart(model, 'forearm'), 'addPart forearm');
  ok(core.setTool('pen'), 'setTool pen');
  core.setCurrentPart(torso);
  ok(gesture(core, along(200, 100, 200, 300)), 'the torso stroke');
  core.setCurrentPart(upper);
  ok(gesture(core, along(205, 120, 295, 120)), 'the upper arm stroke');
  core.setCurrentPart(fore);
  ok(gesture(core, along(305, 120, 395, 120)), 'the forearm stroke');
  const shoulder = ok(core.addBone(model, '', ...SHOULDER, ...ELBOW, 'shoulder'), 'addBone shoulder');
  const elbow = ok(core.addBone(model, shoulder, 0, 0, ...HAND, 'elbow'), 'addBone elbow');
  // The binding results, as the core returned them (a test checks both were accepted).
  const bound = [core.bindPart(model, upper, shoulder), core.bindPart(model, fore, elbow)];
  const inst = ok(core.addInstance(model), 'addInstance');
  core.setCameraView(true);
  // Camera view frames the output's field on the canvas; the gestures below are written in
  // picture px, so the canvas shows the picture unscaled from its corner.
  ok(core.setView(0, 0, 1, 0), 'setView');
  core.goToFrame(0);
  core.frame();
  return { core, model, torso, upper, fore, shoulder, elbow, inst, bound };
}

/// The bone's entry of screenBones.
export const screenBone = (core, inst, boneId) => ok(core.screenBones(inst), 'screenBones').find((b) => b.boneId === boneId);
export const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
