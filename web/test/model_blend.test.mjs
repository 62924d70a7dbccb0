// In-betweening through the wasm module, driven as the page drives it: a model made with the
// Studio's calls, a stroke drawn with pointer records, a second extreme made by "copy and
// re-edit" (the copy moved with the select tool's numeric transform). On an extreme the drawing shown is that
// extreme exactly; midway the control points and widths are the averages; the animation
// through the camera at rest ends on its last key's extreme. Refusals are values.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';

import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

function gesture(points, device = 1) {
  const q = new RecordQueue();
  points.forEach(([x, y, p = 0.6], i) => q.push(i === 0 ? Phase.Down : Phase.Move, device, 0, x, y, p, 0, 0, i * 4));
  const [x, y, p = 0.6] = points.at(-1);
  q.push(Phase.Up, device, 0, x, y, p, 0, 0, points.length * 4);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the gesture');
  core.frame();
}

const wave = (dy = 0) => Array.from({ length: 61 }, (_, i) =>
  [100 + i * 5, 200 + dy + 30 * Math.sin(i / 9), 0.3 + 0.5 * (i / 60)]);

/// Paths of the drawing shown by the last frame.
function shown() {
  const out = [];
  for (let i = 0; ; i++) {
    const p = core.drawingPath(i);
    if (!p) return out;
    out.push({ id: p.id, points: [...p.points], widths: [...p.widths] });
  }
}

function assertClose(actual, expected, tol, what) {
  assert.equal(actual.length, expected.length, `${what}: length`);
  for (let i = 0; i < expected.length; i++) {
    assert.ok(Math.abs(actual[i] - expected[i]) <= tol, `${what}[${i}]: ${actual[i]} vs ${expected[i]}`);
  }
}

let modelId, front, side, frontPaths, sidePaths;

test('a model drawn in two extremes: front at yaw 0, the copy moved down at yaw 90', () => {
  core.newProject();
  modelId = ok(core.createModel('wave', false));
  assert.ok(modelId);
  assert.equal(core.selectedModel(), modelId);
  front = core.sliders().editing;
  assert.ok(front, 'the first extreme is edited');
  assert.equal(core.canDraw(), true);
  core.setTool('pen');
  gesture(wave());
  frontPaths = shown();
  assert.equal(frontPaths.length, 1);

  ok(core.setChannel('yaw', 90));
  core.frame();
  assert.equal(core.sliders().editing, '', 'off the extreme: viewing an in-between');
  assert.equal(core.canDraw(), true, 'an edit there would make an extreme');
  side = ok(core.createExtreme());
  assert.ok(side);
  assert.equal(core.sliders().editing, side);
  ok(core.setTool('select'));
  ok(core.selectAll());
  assert.equal(core.selectionCount(), 1);
  ok(core.transformSelection(0, 100, 0, 1, 1));
  core.frame();
  sidePaths = shown();
  assert.equal(sidePaths[0].id, frontPaths[0].id, 'the same curve, matched by id');
  assert.ok(Math.abs(sidePaths[0].points[1] - frontPaths[0].points[1] - 100) < 1e-6, 'moved 100 px down');
  assert.deepEqual(core.modelInfo(modelId).extremes.map((e) => e.coords), [[0, 0], [90, 0]]);
});

test('on each extreme the in-between is that extreme exactly', () => {
  ok(core.setChannel('yaw', 1));  // leave the extreme, then come back onto it from the in-between side
  ok(core.setChannel('yaw', 0));
  core.frame();
  assertClose(shown()[0].points, frontPaths[0].points, 1e-9, 'front');
  ok(core.setChannel('yaw', 90));
  core.frame();
  assertClose(shown()[0].points, sidePaths[0].points, 1e-9, 'side');
});

test('midway between the two extremes control points and widths are the averages', () => {
  ok(core.setChannel('yaw', 45));
  core.frame();
  const mid = shown();
  assert.equal(mid.length, 1);
  const avg = (a, b) => a.map((v, i) => (v + b[i]) / 2);
  assertClose(mid[0].points, avg(frontPaths[0].points, sidePaths[0].points), 1e-4, 'points');
  assertClose(mid[0].widths, avg(frontPaths[0].widths, sidePaths[0].widths), 1e-4, 'widths');
  ok(core.setChannel('yaw', 22.5));
  core.frame();
  const quarter = shown()[0].points;
  assert.ok(Math.abs(quarter[1] - (frontPaths[0].points[1] + 25)) < 1e-4, 'a quarter of the way: 25 px down');
});

test('keys on the instance yaw animate between the extremes through the camera at rest', () => {
  const inst = ok(core.addInstance(modelId));
  assert.ok(inst);
  ok(core.setKey(inst, 'yaw', 0, 0, 'linear', 0, 0, 0));
  ok(core.setKey(inst, 'yaw', 23, 90, 'linear', 0, 0, 0));
  assert.deepEqual(core.timelineInfo().tracks.find((t) => t.object === inst).keys.map((k) => [k.frame, k.value]),
    [[0, 0], [23, 90]]);
  core.setCameraView(true);
  core.goToFrame(0);
  core.frame();
  assert.equal(core.canDraw(), false, 'the camera view is not a drawing');
  assertClose(shown()[0].points, frontPaths[0].points, 1e-6, 'frame 0');
  core.goToFrame(23);
  core.frame();
  assertClose(shown()[0].points, sidePaths[0].points, 1e-6, 'frame 23 (the last key)');
  assert.equal(ok(core.propertyValue(inst, 'yaw')), 90);
  core.goToFrame(11.5);
  core.frame();
  assert.ok(Math.abs(shown()[0].points[1] - (frontPaths[0].points[1] + 50)) < 1e-3, 'midway in time, midway in shape');
  assert.ok(core.stats().evaluateMs >= 0);
  core.setCameraView(false);
});

test('refused calls return a refusal with a reason and change nothing', () => {
  const revision = core.documentRevision();
  const project = core.saveProject();
  const refusals = [
    () => core.setChannel('no-such-channel', 3),
    () => core.editExtreme('no-such-extreme'),
    () => core.selectModel('no-such-model'),
    () => core.setFps(13),
    () => core.setFrameCount(0),
    () => core.moveKey('camera', 'zoom', 5, 6),
    () => core.deleteKey('camera', 'zoom', 5),
    () => core.setProperty('camera', 'zoom', -1),
    () => core.setProperty('nobody', 'yaw', 10),
    () => core.addInstance('no-such-model'),
    () => { ok(core.setChannel('yaw', 90)); return core.createExtreme(); },  // one sits there already
  ];
  for (const [i, f] of refusals.entries()) refused(f(), undefined, `refusal ${i}`);
  assert.equal(core.documentRevision(), revision);
  assert.equal(core.saveProject(), project);
});

test('the project saves the model, scene and keys and loads back to the same animation', () => {
  const text = core.saveProject();
  core.setCameraView(true);
  core.goToFrame(7);
  core.frame();
  const before7 = shown();
  ok(core.loadProject(text));
  assert.equal(core.selectedModel(), '', 'opening a project selects no model');
  core.setCameraView(true);
  core.goToFrame(7);
  core.frame();
  const after7 = shown();
  assert.deepEqual(after7.map((p) => p.id), before7.map((p) => p.id));
  // The file stores positions on a 0.001 px grid.
  after7.forEach((p, i) => assertClose(p.points, before7[i].points, 1e-3, `stroke ${i} after loading`));
});

test('the shipped 2.5D examples open, and their keyed frames show their extremes', async () => {
  const { readFileSync } = await import('node:fs');
  const { root } = await import('./support/load_core.mjs');
  const cases = { house: [[0, [0, 0]], [18, [30, 0]], [36, [30, 45]], [54, [0, 45]]], // The head turns both ways now (front, three-quarter and profile on either side): 45 and 315
    // are halfway through its eased turns.
    head: [[0, [0, 0]], [12, [45, 0]], [18, [90, 0]], [50, [315, 0]], [56, [270, 0]]] };
  for (const [name, checks] of Object.entries(cases)) {
    ok(core.loadProject(readFileSync(`${root}public/examples/${name}.inkbetween.json`, 'utf8')), name);
    const m = core.modelInfo(core.models()[0].id);
    assert.deepEqual(m.extremes.map((e) => e.coords), checks.map(([, c]) => c).sort((a, b) => a[0] - b[0] || a[1] - b[1])
      .filter((c, i, all) => name !== 'house' || all.findIndex((d) => d[0] === c[0] && d[1] === c[1]) === i));
    for (const [frame, coords] of checks) {
      core.setCameraView(true);
      core.goToFrame(frame);
      core.frame();
      const picture = shown();
      const extreme = m.extremes.find((e) => e.coords[0] === coords[0] && e.coords[1] === coords[1]);
      ok(core.editExtreme(extreme.id));
      core.frame();
      // The extreme as edited also shows its hidden curves, faintly: compare the visible ones.
      const visible = shown().filter((p) => picture.some((q) => q.id === p.id));
      assert.equal(picture.length, visible.length, `${name} frame ${frame}: the same curves`);
      // In-betweens refine curves to a common segment structure without changing their shape:
      // every anchor of the extreme's curve is an anchor of the picture's.
      for (const p of visible) {
        const q = picture.find((x) => x.id === p.id).points;
        for (let k = 0; k < p.points.length; k += 6) {
          const found = q.some((_, j) => j % 6 === 0 && Math.hypot(q[j] - p.points[k], q[j + 1] - p.points[k + 1]) < 1e-3);
          assert.ok(found, `${name} frame ${frame} ${p.id}: anchor ${k / 6} (${p.points[k]}, ${p.points[k + 1]})`);
        }
      }
    }
  }
});
