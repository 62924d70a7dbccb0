import test from 'node:test';
import assert from 'node:assert/strict';

import { DEFAULT_BRUSH, hexToRgb, mergeBrush } from '../src/brush.js';
import { RecordQueue, Phase, RECORD_SIZE } from '../src/records.js';
import { commandForKey } from '../src/shortcuts.js';
import { projectName } from '../src/studio.js';
import { clampZoom, MAX_ZOOM, toScene, wheelZoomFactor, zoomAbout } from '../src/view.js';

test('zooming about a point keeps the scene point under it', () => {
  const v = { panX: 30, panY: -12, zoom: 1.5 };
  const before = toScene(v, 200, 120);
  const after = zoomAbout(v, 200, 120, 2.5);
  assert.equal(after.zoom, 3.75);
  const s = toScene(after, 200, 120);
  assert.ok(Math.abs(s.x - before.x) < 1e-9 && Math.abs(s.y - before.y) < 1e-9);
});

test('zoom is clamped and the wheel zooms in for negative deltaY', () => {
  assert.equal(clampZoom(1e6), MAX_ZOOM);
  assert.ok(wheelZoomFactor({ deltaY: -100, deltaMode: 0 }) > 1);
  assert.ok(wheelZoomFactor({ deltaY: 100, deltaMode: 0 }) < 1);
  assert.ok(wheelZoomFactor({ deltaY: -3, deltaMode: 1 }) > 1);
});

test('shortcuts map keys to commands', () => {
  const k = (key, mods = {}) => commandForKey({ key, ...mods });
  assert.equal(k('p'), 'tool.pen');
  assert.equal(k('E'), 'tool.eraser');
  assert.equal(k('v'), 'tool.select');
  assert.equal(k('z', { ctrlKey: true }), 'edit.undo');
  assert.equal(k('z', { metaKey: true }), 'edit.undo');
  assert.equal(k('Z', { ctrlKey: true, shiftKey: true }), 'edit.redo');
  assert.equal(k('y', { ctrlKey: true }), 'edit.redo');
  assert.equal(k('Delete'), 'selection.delete');
  assert.equal(k('Backspace'), 'selection.delete');
  assert.equal(k('d', { ctrlKey: true }), 'selection.duplicate');
  assert.equal(k('0'), 'view.fit');
  assert.equal(k('f'), 'view.fit');
  assert.equal(k('+'), 'view.zoomIn');
  assert.equal(k('-'), 'view.zoomOut');
  assert.equal(k('s', { ctrlKey: true }), 'file.save');
  assert.equal(k('o', { ctrlKey: true }), 'file.open');
  assert.equal(k('a', { ctrlKey: true }), 'selection.all');
  assert.equal(k('l'), 'selection.toggleClosed');
  assert.equal(k('L'), 'selection.toggleClosed');
  assert.equal(k('l', { ctrlKey: true }), null);
  assert.equal(k('z'), null);
  assert.equal(k('p', { altKey: true }), null);
});

test('brush settings stay in range and widths stay ordered', () => {
  const b = mergeBrush(DEFAULT_BRUSH, { minWidth: 9, maxWidth: 2, stabiliser: 7, color: 'nope', gamma: NaN });
  assert.deepEqual([b.minWidth, b.maxWidth], [2, 9]);
  assert.equal(b.stabiliser, 1);
  assert.equal(b.color, DEFAULT_BRUSH.color);
  assert.equal(b.gamma, DEFAULT_BRUSH.gamma);
  assert.equal(DEFAULT_BRUSH.stabiliser, 0, 'the stabiliser is off by default');
  assert.deepEqual(hexToRgb('#ff8000'), [1, 128 / 255, 0]);
  assert.equal(DEFAULT_BRUSH.oversketch, true, 'oversketch is on by default');
  assert.equal(mergeBrush(DEFAULT_BRUSH, { oversketch: 0 }).oversketch, false);
  assert.equal(mergeBrush(DEFAULT_BRUSH, {}).oversketch, true);
});

test('the record queue grows and hands over each record once', () => {
  const q = new RecordQueue(2);
  for (let i = 0; i < 50; i++) q.push(Phase.Move, 1, 0, i, 0, 0.5, 0, 0, i);
  const { data, count } = q.take();
  assert.equal(count, 50);
  assert.equal(data.length, 50 * RECORD_SIZE);
  assert.equal(data[49 * RECORD_SIZE + 3], 49);
  assert.equal(q.take().count, 0);
});

test('project names come from file names', () => {
  assert.equal(projectName('walk-cycle.inkbetween.json'), 'walk-cycle');
  assert.equal(projectName('C:\\x\\ball.json'), 'ball');
  assert.equal(projectName(undefined, 'from file'), 'from file');
  assert.equal(projectName(), 'untitled');
});
