// The pure parts of the animation UI: real-time playback arithmetic, going to keys, frame
// ruler mapping, slider snapping onto extremes, and what a drop in the sorting order means.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { frameAt, neighbourKey, Playback } from '../src/playback.js';
import { snapToExtreme } from '../src/pose_panel.js';
import { blocksOf, dropAction } from '../src/sorting_panel.js';
import { frameX, xFrame } from '../src/timeline_panel.js';

test('playback advances one frame per 1/fps seconds from where it started', () => {
  assert.equal(frameAt(0, { startFrame: 3, fps: 24, frameCount: 48 }).frame, 3);
  assert.equal(frameAt(1000 / 24 - 0.5, { startFrame: 3, fps: 24, frameCount: 48 }).frame, 3);
  assert.equal(frameAt(1000 / 24, { startFrame: 3, fps: 24, frameCount: 48 }).frame, 4);
  assert.equal(frameAt(1000, { fps: 12, frameCount: 48 }).frame, 12);
  assert.equal(frameAt(1000, { fps: 30, frameCount: 48 }).frame, 30);
});

test('without loop playback stops on the last frame; with loop it wraps to frame 0', () => {
  assert.deepEqual(frameAt(5000, { fps: 24, frameCount: 24, loop: false }), { frame: 23, ended: true });
  assert.deepEqual(frameAt(1000, { fps: 24, frameCount: 24, loop: true }), { frame: 0, ended: false });
  assert.deepEqual(frameAt(1250, { fps: 24, frameCount: 24, loop: true }), { frame: 6, ended: false });
});

test('a Playback clock stops itself at the end and restarts from 0 when played again', () => {
  let now = 0;
  const p = new Playback(() => now);
  p.loop = false;
  p.play(20, 24);
  now = 1000 / 24 * 2;
  assert.equal(p.tick(24, 24), 22);
  now = 10000;
  assert.equal(p.tick(24, 24), 23);
  assert.equal(p.playing, false);
  assert.equal(p.tick(24, 24), null);
  p.play(23, 24);
  now += 1;
  assert.equal(p.tick(24, 24), 0);
});

test('previous and next key skip the current frame and stay put at the ends', () => {
  const frames = [23, 0, 12, 12];
  assert.equal(neighbourKey(frames, 12, 1), 23);
  assert.equal(neighbourKey(frames, 12, -1), 0);
  assert.equal(neighbourKey(frames, 5, 1), 12);
  assert.equal(neighbourKey(frames, 23, 1), null);
  assert.equal(neighbourKey(frames, 0, -1), null);
});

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

test('dropping a curve of a part moves it within its part; a loose curve moves among blocks', () => {
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'e' }, 0), ['moveCurve', 'e', 3]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'c' }, 2), ['moveCurve', 'c', 5]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'loose' }, 0), ['moveCurve', 'loose', 0]);
  assert.deepEqual(dropAction(order, { kind: 'curve', id: 'loose' }, 2), ['moveCurve', 'loose', 5]);
  assert.equal(dropAction(order, { kind: 'curve', id: 'nope' }, 0), null);
});
