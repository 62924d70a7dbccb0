// Drawn arcs of motion through the wasm module, as the page calls it: the house example, the
// Path tool on the camera's picture, pen records for an arch; the binding's instancePositionAt,
// hasMotionPath, removeMotionPath and timelineInfo().motionPaths; refusals as values.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { loadCore, root } from './support/load_core.mjs';
import { gesture } from './support/figure.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

const arch = (lift = 0) => Array.from({ length: 61 }, (_, k) => {
  const a = Math.PI * (1 - k / 60);
  return [400 + 200 * Math.cos(a), 400 - 200 * Math.sin(a) - lift];
});

function openHouse() {
  ok(core.loadProject(readFileSync(`${root}public/examples/house.inkbetween.json`, 'utf8')), 'house');
  core.goToFrame(0);
  core.setCameraView(true);
  ok(core.setTool('path'), 'the Path tool');
  core.frame();
}

test('a path drawn with pen records moves the instance along it', () => {
  openHouse();
  assert.equal(core.hasMotionPath('i1000'), false);
  ok(gesture(core, arch()), 'drawn');
  assert.equal(core.hasMotionPath('i1000'), true);
  assert.deepEqual(core.timelineInfo().motionPaths, ['i1000']);
  const frames = core.timelineInfo().frameCount;
  const start = ok(core.instancePositionAt('i1000', 0), 'frame 0');
  const mid = ok(core.instancePositionAt('i1000', (frames - 1) / 2), 'middle');
  const end = ok(core.instancePositionAt('i1000', frames - 1), 'last');
  const near = (p, q, d) => assert.ok(Math.hypot(p[0] - q[0], p[1] - q[1]) < d, `${p} near ${q}`);
  // The camera view is fitted on the output, so compare in its own terms: the ends and the top
  // of the arch are 200 units of the drawing apart, in the same proportions.
  const scale = (end[0] - start[0]) / 400;
  assert.ok(scale > 0.5, `the path runs left to right (${scale})`);
  near(mid, [(start[0] + end[0]) / 2, start[1] - 200 * scale], 2 * scale);
  assert.equal(core.canUndo(), true);
});

test('refusals are values and change nothing', () => {
  const r = core.instancePositionAt('i404', 3);
  assert.equal(r.ok, false);
  assert.match(r.error, /no instance i404/);
  assert.equal(core.instancePositionAt('i1000', NaN).ok, false);
  const removed = core.removeMotionPath('i404');
  assert.equal(removed.ok, false);
  assert.match(removed.error, /no path/);
  assert.equal(core.hasMotionPath('i1000'), true);
});

test('remove takes the path away in one step, undo brings it back; save and load keep it', () => {
  ok(core.removeMotionPath('i1000'), 'removed');
  assert.deepEqual(core.timelineInfo().motionPaths, []);
  ok(core.undo(), 'undo');
  assert.deepEqual(core.timelineInfo().motionPaths, ['i1000']);
  const at = ok(core.instancePositionAt('i1000', 20), 'frame 20');
  const text = core.saveProject();
  assert.match(text, /"motionPaths":\[/);
  ok(core.loadProject(text), 'reloaded');
  const again = ok(core.instancePositionAt('i1000', 20), 'frame 20 again');
  assert.ok(Math.hypot(again[0] - at[0], again[1] - at[1]) < 0.01);
});
