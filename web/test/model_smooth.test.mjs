// The model's blend mode through the wasm module: three extremes on the yaw axis, a line drawn
// with pointer records at y 200 (yaw 0), moved to y 300 at yaw 45 and left there at yaw 90.
// Linear in-betweens are straight mixes of the two neighbours; Smooth (Catmull-Rom through the
// neighbouring extremes) passes through the same extremes without the kink at yaw 45, so between
// 45 and 90 it swings beyond y 300. The setting is one undoable edit and is saved in the file.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';

import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

let core, modelId;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

function draw(points) {
  const q = new RecordQueue();
  points.forEach(([x, y], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x, y, 0.6, 0, 0, i * 4));
  q.push(Phase.Up, 1, 0, ...points.at(-1), 0.6, 0, 0, points.length * 4);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the line');
  core.frame();
}

/// Mean y of the control points of the drawing shown at yaw `yaw`.
function meanYAt(yaw) {
  ok(core.setChannel('yaw', yaw), `yaw ${yaw}`);
  core.frame();
  const p = core.drawingPath(0);
  assert.ok(p, `a drawing at yaw ${yaw}`);
  let sum = 0, n = 0;
  for (let k = 1; k < p.points.length; k += 2) { sum += p.points[k]; n++; }
  return sum / n;
}

function copyAndMove(yaw, dy) {
  ok(core.setChannel('yaw', yaw));
  assert.ok(ok(core.createExtreme()));
  ok(core.selectAll());
  ok(core.transformSelection(0, dy, 0, 1, 1));
  core.clearSelection();
}

test('three extremes on the yaw axis: linear in-betweens mix the two neighbours', () => {
  core.newProject();
  modelId = ok(core.createModel('swing', false));
  assert.ok(modelId);
  core.setTool('pen');
  draw(Array.from({ length: 31 }, (_, i) => [100 + i * 10, 200]));
  copyAndMove(45, 100);
  copyAndMove(90, 0);
  assert.deepEqual(core.modelInfo(modelId).extremes.map((e) => e.coords[0]), [0, 45, 90]);
  assert.equal(core.modelInfo(modelId).blend, 'linear');
  assert.ok(Math.abs(meanYAt(22.5) - 250) < 1e-6);
  assert.ok(Math.abs(meanYAt(67.5) - 300) < 1e-6, 'between two extremes at y 300 the line stays there');
});

test('smooth blending changes the in-between and keeps the extremes exact', () => {
  const revision = core.documentRevision();
  ok(core.setModelBlend(modelId, 'smooth'));
  assert.ok(core.documentRevision() > revision, 'an edit of the document');
  assert.equal(core.modelInfo(modelId).blend, 'smooth');
  const swing = meanYAt(67.5);
  assert.ok(swing > 301, `the curve through y 200, 300, 300 swings past 300 after the middle extreme (${swing})`);
  assert.ok(Math.abs(meanYAt(22.5) - 250) > 1, 'and bends between the first two');
  for (const [yaw, y] of [[0, 200], [45, 300], [90, 300]]) assert.ok(Math.abs(meanYAt(yaw) - y) < 1e-6, `extreme at ${yaw}`);
});

test('the blend mode undoes, redoes, is refused for unknown names, and is saved', () => {
  ok(core.undo());
  assert.equal(core.modelInfo(modelId).blend, 'linear');
  assert.ok(Math.abs(meanYAt(67.5) - 300) < 1e-6);
  ok(core.redo());
  assert.equal(core.modelInfo(modelId).blend, 'smooth');
  const swing = meanYAt(67.5);

  const text = core.saveProject();
  refused(core.setModelBlend(modelId, 'cubic'), /linear|smooth/);
  refused(core.setModelBlend('no-such-model', 'linear'));
  assert.equal(core.saveProject(), text, 'refusals change nothing');

  assert.equal(JSON.parse(text).models[0].blend, 'smooth');
  ok(core.loadProject(text));
  assert.equal(core.modelInfo(modelId).blend, 'smooth');
  ok(core.selectModel(modelId));
  assert.ok(Math.abs(meanYAt(67.5) - swing) < 1e-3, 'the same in-between after loading');
});

test('a custom channel can be renamed, undoably', () => {
  const ch = ok(core.addChannel(modelId, 'smile', 0, 100, 0));
  assert.ok(ch);
  ok(core.renameChannel(modelId, ch, 'grin'));
  assert.equal(core.modelInfo(modelId).channels.find((c) => c.id === ch).name, 'grin');
  ok(core.undo());
  assert.equal(core.modelInfo(modelId).channels.find((c) => c.id === ch).name, 'smile');
  refused(core.renameChannel(modelId, 'no-such-channel', 'x'));
});
