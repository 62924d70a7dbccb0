// The pure parts of the animation UI: frame ruler mapping, slider snapping onto extremes, and
// what a drop in the sorting order means. (Playback arithmetic and going to keys are the core's
// now: native_tests/studio/playhead_test.cpp, studio_timeline_test.cpp and playhead.test.mjs.)
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { snapToExtreme } from '../src/sliders_panel.js';
import { blocksOf, dropAction } from '../src/sorting_panel.js';
import { frameX, xFrame } from '../src/timeline_panel.js';

test('the ruler maps frames to lane pixels and back', () => {
  for (const [count, width] of [[24, 480], [48, 700], [7, 333]]) {
    for (let f = 0; f < count; f++) assert.equal(xFrame(frameX(f, count, width), count, width), f);
  }
  assert.equal(xFrame(-50, 24, 480), 0);
  assert.equal(xFrame(10000, 24, 480), 23);
});

test('a slider snaps onto an extreme on its axis only where the other channels match', () => {
  const model = { extremes: [{ coords: [0, 0] }, { coords: [90, 0] }, { coords: [45, 30] }] };
  assert.equal(snapToExtreme(88.5, 0, model, [50, 0], 2), 90);
  assert.equal(snapToExtreme(87, 0, model, [50, 0], 2), 87);
  assert.equal(snapToExtreme(44, 0, model, [50, 0], 2), 44, 'the extreme at 45 has pitch 30');
  assert.equal(snapToExtreme(44, 0, model, [50, 30], 2), 45);
});

const order = {
  parts: [{ id: 'head' }, { id: 'eye' }],
  curves: [
    { id: 'a', partId: 'head' }, { id: 'b', partId: 'head' }, { id: 'loose', partId: '' },
    { id: 'c', partId: 'eye' }, { id: 'd', partId: 'eye' }, { id: 'e', partId: 'eye' },
  ],
};

test('the drawing order groups the curves of a part into one block', () => {
  assert.deepEqual(blocksOf(order).map((b) => [b.partId, b.curves.map((c) => c.id).join('')]),
    [['head', 'ab'], ['', 'loose'], ['eye', 'cde']]);
});

test('dropping a part moves its block; its first curve lands after the blocks above the slot', () => {
  assert.deepEqual(dropAction(order, { kind: 'part', id: 'eye' }, 0), ['movePart', 'eye', 0]);
  assert.deepEqual(dropAction(order, { kind: 'part', id: 'head' }, 2), ['movePart', 'head', 4]);
  assert.deepEqual(dropAction(order, { kind: 'part', id: 'head' }, 1), ['movePart', 'head', 1]);
});

test('a part split by another part\'s curve is two blocks, each titled: runs 0 and 1', () => {
  const split = { parts: [{ id: 'head' }, { id: 'eye' }], curves: [
    { id: 'a', partId: 'head' }, { id: 'c', partId: 'eye' }, { id: 'b', partId: 'head' }, { id: 'd', partId: 'head' }] };
  assert.deepEqual(blocksOf(split).map((b) => [b.partId, b.run, b.curves.map((c) => c.id).join('')]),
    [['head', 0, 'a'], ['eye', 0, 'c'], ['head', 1, 'bd']]);
  // Dragging the stray run's title moves from that run, not from the part's first block.
  assert.deepEqual(dropAction(split, { kind: 'part', id: 'head', run: 1 }, 0), ['movePart', 'head', 0]);
  assert.deepEqual(dropAction(split, { kind: 'part', id: 'head', run: 0 }, 2), ['movePart', 'head', 3]);
  assert.equal(dropAction(split, { kind: 'part', id: 'head', run: 2 }, 0), null);
});

test('dropping a curve of a part moves it within its part; a loose curve moves among blocks', () => {
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'e' }, 0), ['moveCurve', 'e', 3]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'c' }, 2), ['moveCurve', 'c', 5]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'loose' }, 0), ['moveCurve', 'loose', 0]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'loose' }, 2), ['moveCurve', 'loose', 5]);
  assert.equal(dropAction(order, { kind: 'curve', id: 'nope' }, 0), null);
});

test('a slider dragged follows the pointer over its travel, ten times finer from where Shift went down', async () => {
  const { dragValue, toStep, FINE } = await import('../src/slider_drag.js');
  const g = { left: 100, width: 200, min: 0, max: 360 };
  assert.equal(dragValue(g, 100, null), 0);
  assert.equal(dragValue(g, 200, null), 180);
  assert.equal(dragValue(g, 50, null), 0, 'clamped before the start');
  assert.equal(dragValue(g, 900, null), 360, 'clamped past the end');
  assert.equal(dragValue(g, 220, { x: 200, value: 180 }), 180 + 20 * 1.8 / FINE);
  assert.equal(toStep(45.26, 0, 0.1), 45.3);
  assert.equal(toStep(45.26, 0, 1), 45);
  assert.equal(toStep(45.26, 0, NaN), 45.26, 'no step leaves the value');
  assert.equal(toStep(-0.26, -1, 0.5), -0.5, 'steps count from the minimum');
});
