// The 3D section without a page (web/src/approx_text.js) and every approx binding
// (wasm/bind_approx.cpp) on the built module, as the panel calls them: New object armed and a
// circle drawn with pen records becoming an object, its transform typed, silhouettes copied, a
// new extreme from the pose, paint with the pen, refusals, and save and open.
import test from 'node:test';
import assert from 'node:assert/strict';

import { approxSummary, modeHint, SHAPES, TRANSFORM_FIELDS, transformShown, typedTransform } from '../src/approx_text.js';
import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

const REST = [0, 0, 0, 0, 0, 0, 1, 1, 1];

test('a typed number changes one of the nine; anything else changes nothing', () => {
  assert.equal(TRANSFORM_FIELDS.length, 9);
  assert.deepEqual(SHAPES.map((s) => s.value), ['auto', 'ellipsoid', 'inflated']);
  assert.deepEqual(typedTransform(REST, 3, '30'), [0, 0, 0, 30, 0, 0, 1, 1, 1]);
  assert.deepEqual(typedTransform(REST, 8, ' 0.5 '), [0, 0, 0, 0, 0, 0, 1, 1, 0.5]);
  for (const bad of ['', ' ', 'abc', 'NaN', 'Infinity', '1e999']) assert.equal(typedTransform(REST, 0, bad), null, bad);
  assert.equal(typedTransform(REST, 9, '1'), null);
  assert.equal(typedTransform([1, 2], 0, '1'), null);
});

test('the transform shown is the selected object\'s, else the whole model\'s', () => {
  const info = { selectedObject: 'o2', modelTransform: REST, objects: [{ id: 'o2', name: 'nose', transform: [1, 2, 3, 0, 0, 0, 1, 1, 1] }], paint: [], particles: 0, silhouetteCurves: 0 };
  assert.deepEqual(transformShown(info), [1, 2, 3, 0, 0, 0, 1, 1, 1]);
  assert.deepEqual(transformShown({ ...info, selectedObject: '' }), REST);
  assert.equal(transformShown(null), null);
  assert.match(modeHint('object', info), /nose/);
  assert.match(modeHint('object', { ...info, selectedObject: '' }), /closed round form/);
  assert.match(modeHint('paint', info), /Paint/);
  assert.match(approxSummary({ ...info, extreme: 'e1', posed: true }), /^1 object, 0 paint strokes \(0 particles\), 0 silhouette curves; posed in e1$/);
  assert.match(approxSummary({ ...info, objects: [] }), /No 3D objects yet/);
});

function stroke(core, points) {
  const q = new RecordQueue();
  points.forEach(([x, y], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x, y, 0.6, 0, 0, i * 8));
  const [x, y] = points[points.length - 1];
  q.push(Phase.Up, 1, 0, x, y, 0.6, 0, 0, points.length * 8 + 8);
  const { data, count } = q.take();
  const r = core.pointer(data, count);
  core.frame();
  return r;
}
const circle = (cx, cy, r, n = 48) => Array.from({ length: n + 1 }, (_, i) => [cx + r * Math.cos(2 * Math.PI * i / n), cy + r * Math.sin(2 * Math.PI * i / n)]);
const line = ([x0, y0], [x1, y1], n = 30) => Array.from({ length: n + 1 }, (_, i) => [x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n]);

test('an object from a pen circle, turned by numbers, inked, copied to a new extreme and painted', async () => {
  const core = await loadCore();
  ok(core.resize(800, 600, 1));
  const model = ok(core.createModel('Head', false));
  ok(core.setApproxMode('object'));
  ok(stroke(core, circle(400, 300, 80)), 'the circle');
  let info = ok(core.approxInfo(''));
  for (const f of ['modelId', 'extreme', 'posed', 'modelTransform', 'pivot', 'objects', 'paint', 'particles', 'silhouetteCurves', 'mode', 'selectedObject', 'primitive', 'showSilhouettes'])
    assert.ok(f in info, f);
  assert.equal(info.modelId, model);
  assert.equal(info.objects.length, 1);
  assert.equal(info.objects[0].name, 'Object 1');
  assert.equal(info.objects[0].shape, 'auto');
  assert.ok(info.objects[0].triangles > 100);
  assert.equal(info.mode, 'object');
  assert.deepEqual(info.modelTransform, REST);
  const object = info.objects[0].id;

  assert.equal(refused(core.setApproxMode('sculpt')), 'no 3D mode "sculpt" (the modes: draw, object, paint, transform)');
  assert.match(refused(core.setApproxTransform('', [0, 0, 0])), /nine numbers/);
  assert.match(refused(core.setApproxTransform('', [0, 0, 0, 0, 0, 0, 0, 1, 1])), /scale\[0\]/);
  ok(core.setApproxTransform('', [0, 0, 0, 0, 0, 20, 1, 1, 1]));
  info = ok(core.approxInfo(''));
  assert.equal(info.posed, true);
  assert.equal(info.modelTransform[5], 20);
  ok(core.setApproxObjectDepth(object, 0.5));
  assert.match(refused(core.setApproxObjectDepth(object, 9)), /0\.05/);
  ok(core.setApproxObjectShape(object, 'inflated'));
  assert.equal(ok(core.approxInfo('')).objects[0].shape, 'inflated');
  assert.match(refused(core.setApproxObjectShape(object, 'cube')), /no shape/);
  ok(core.setApproxObjectName(object, 'head'));

  ok(core.copySilhouettes());
  assert.equal(ok(core.approxInfo('')).silhouetteCurves, 1);
  core.setShowSilhouettes(false);
  assert.equal(ok(core.approxInfo('')).showSilhouettes, false);

  ok(core.setApproxMode('paint'));
  ok(stroke(core, line([370, 300], [430, 300])), 'paint');
  info = ok(core.approxInfo(''));
  assert.equal(info.paint.length, 1);
  assert.ok(info.paint[0].particles > 3, `${info.paint[0].particles} particles`);

  const text = core.saveProject();
  assert.match(text, /"version":11,/);
  assert.match(text, /"approx":\{"pivot":/);
  const other = await loadCore();
  ok(other.loadProject(text));
  assert.equal(other.saveProject(), text);
  ok(core.deletePaintStroke(info.paint[0].id));
  assert.equal(ok(core.approxInfo('')).paint.length, 0);
  ok(core.deleteApproxObject(object));
  assert.equal(ok(core.approxInfo('')).objects.length, 0);
  other.dispose();
  core.dispose();
});

test('paint with no object is refused with what to do', async () => {
  const core = await loadCore();
  ok(core.resize(800, 600, 1));
  ok(core.createModel('Empty', false));
  ok(core.setApproxMode('paint'));
  assert.equal(refused(stroke(core, line([100, 100], [200, 100]))), 'Paint lands on objects: make one first');
  assert.equal(refused(core.copySilhouettes()), 'the model has no 3D objects: draw one with New object first');
  core.dispose();
});
