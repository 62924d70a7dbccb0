import test from 'node:test';
import assert from 'node:assert/strict';

import { PointerRouter } from '../src/pointer_router.js';
import { Device, FLAG_ERASER_END, FLAG_PLAIN_STROKE, Field, Phase, RECORD_SIZE } from '../src/records.js';
import { at, pointer, recordingView } from './support/fake_events.mjs';

function records(router) {
  const { data, count } = router.take();
  const out = [];
  for (let i = 0; i < count; i++) {
    const r = data.subarray(i * RECORD_SIZE, (i + 1) * RECORD_SIZE);
    out.push({ phase: r[Field.Phase], device: r[Field.DeviceKind], flags: r[Field.Flags], x: r[Field.X],
      y: r[Field.Y], pressure: r[Field.Pressure], tiltX: r[Field.TiltX], tiltY: r[Field.TiltY], time: r[Field.TimeMs] });
  }
  return out;
}

test('every coalesced pen sample reaches the core exactly once, with pressure, tilt and time', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { x: 1, y: 1, pressure: 0.1, time: 10 }), at);
  r.move(pointer('pen', { x: 4, y: 4, coalesced: [
    { x: 2, y: 2, pressure: 0.2, tiltX: 10, tiltY: -5, time: 12 },
    { x: 3, y: 3, pressure: 0.3, time: 14 },
    { x: 4, y: 4, pressure: 0.4, time: 16 }] }), at);
  r.move(pointer('pen', { x: 5, y: 5, pressure: 0.5, time: 18 }), at);  // no coalesced list
  r.up(pointer('pen', { x: 5, y: 5, buttons: 0, pressure: 0, time: 20 }), at);
  const got = records(r);
  assert.deepEqual(got.map((g) => g.phase), [Phase.Down, Phase.Move, Phase.Move, Phase.Move, Phase.Move, Phase.Up]);
  assert.deepEqual(got.map((g) => g.x), [1, 2, 3, 4, 5, 5]);
  assert.deepEqual(got.map((g) => g.pressure), [0.1, 0.2, 0.3, 0.4, 0.5, 0]);
  assert.deepEqual(got.map((g) => g.time), [10, 12, 14, 16, 18, 20]);
  assert.deepEqual([got[1].tiltX, got[1].tiltY], [10, -5]);
  assert.ok(got.every((g) => g.device === Device.Pen));
  assert.equal(records(r).length, 0, 'a batch is handed over once');
});

test('predicted samples are marked, and only the latest predictions survive in a batch', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { x: 0, y: 0, pressure: 0.3 }), at);
  r.move(pointer('pen', { x: 1, y: 0, coalesced: [{ x: 1, y: 0, pressure: 0.3 }],
    predicted: [{ x: 2, y: 0, pressure: 0.3 }, { x: 3, y: 0, pressure: 0.3 }] }), at);
  r.move(pointer('pen', { x: 2, y: 0, coalesced: [{ x: 2, y: 0, pressure: 0.3 }],
    predicted: [{ x: 4, y: 0, pressure: 0.3 }] }), at);
  const got = records(r);
  assert.deepEqual(got.map((g) => [g.phase, g.x]),
    [[Phase.Down, 0], [Phase.Move, 1], [Phase.Move, 2], [Phase.Predicted, 4]]);
});

test('pen up drops pending predictions before the up record', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { pressure: 0.3 }), at);
  r.move(pointer('pen', { x: 1, coalesced: [{ x: 1 }], predicted: [{ x: 9 }] }), at);
  r.up(pointer('pen', { x: 1, buttons: 0 }), at);
  assert.deepEqual(records(r).map((g) => g.phase), [Phase.Down, Phase.Move, Phase.Up]);
});

test('a mouse is a mouse whatever its pressure reads; its samples carry no pressure', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('mouse', { pressure: 0.5 }), at);
  r.move(pointer('mouse', { x: 3, pressure: 0.9 }), at);
  const got = records(r);
  assert.ok(got.every((g) => g.device === Device.Mouse));
  assert.ok(got.every((g) => g.pressure === 0.5));
});

test('a pen reading exactly 0.5 stays a pen', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { pressure: 0.5 }), at);
  assert.equal(records(r)[0].device, Device.Pen);
});

test('the eraser button (buttons & 32) marks the stroke as erasing', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { buttons: 32, pressure: 0.4 }), at);
  r.move(pointer('pen', { buttons: 32, x: 2, pressure: 0.4 }), at);
  assert.ok(records(r).every((g) => g.flags === FLAG_ERASER_END));
  const plain = new PointerRouter(recordingView());
  plain.down(pointer('pen', { buttons: 1, pressure: 0.4 }), at);
  assert.equal(records(plain)[0].flags, 0);
});

test('Alt held at pen-down marks the whole stroke as plain (no oversketch)', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { buttons: 1, pressure: 0.4, altKey: true }), at);
  r.move(pointer('pen', { buttons: 1, x: 2, pressure: 0.4 }), at);  // Alt let go mid-stroke
  r.up(pointer('pen', { buttons: 0, x: 3, pressure: 0 }), at);
  const got = records(r);
  assert.equal(got.length, 3);
  assert.ok(got.every((g) => g.flags === FLAG_PLAIN_STROKE));
  const eraser = new PointerRouter(recordingView());
  eraser.down(pointer('pen', { buttons: 33, pressure: 0.4, altKey: true }), at);
  assert.equal(records(eraser)[0].flags, FLAG_ERASER_END | FLAG_PLAIN_STROKE);
});

test('palm rejection: touches are ignored while a pen is down', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { id: 1, pressure: 0.4 }), at);
  assert.equal(r.down(pointer('touch', { id: 7, x: 50 }), at), 'ignored');
  assert.equal(r.move(pointer('touch', { id: 7, x: 60 }), at), 'ignored');
  r.up(pointer('pen', { id: 1, buttons: 0 }), at);
  assert.ok(records(r).every((g) => g.device === Device.Pen));
});

test('a pen coming down cancels a touch stroke in progress', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('touch', { id: 7 }), at);
  r.down(pointer('pen', { id: 1, pressure: 0.4 }), at);
  const got = records(r);
  assert.deepEqual(got.map((g) => [g.phase, g.device]),
    [[Phase.Down, Device.Touch], [Phase.Cancel, Device.Touch], [Phase.Down, Device.Pen]]);
});

test('one finger draws; a second finger cancels that stroke and pans/zooms', () => {
  const view = recordingView();
  const r = new PointerRouter(view);
  assert.equal(r.down(pointer('touch', { id: 1, x: 0, y: 0 }), at), 'draw');
  assert.equal(r.down(pointer('touch', { id: 2, x: 100, y: 0 }), at), 'gesture');
  assert.equal(r.move(pointer('touch', { id: 2, x: 200, y: 0 }), at), 'gesture');
  assert.deepEqual(records(r).map((g) => g.phase), [Phase.Down, Phase.Cancel]);
  assert.deepEqual(view.pans, [[50, 0]]);
  assert.equal(view.zooms.length, 1);
  assert.equal(view.zooms[0][2], 2);  // fingers twice as far apart
  r.up(pointer('touch', { id: 2, buttons: 0 }), at);
  assert.equal(r.move(pointer('touch', { id: 1, x: 5 }), at), 'ignored', 'no stroke until all fingers lift');
  r.up(pointer('touch', { id: 1, buttons: 0 }), at);
  assert.equal(r.down(pointer('touch', { id: 3 }), at), 'draw');
});

test('middle button and space+drag pan instead of drawing', () => {
  const view = recordingView();
  const r = new PointerRouter(view);
  assert.equal(r.down(pointer('mouse', { buttons: 4, x: 0, y: 0 }), at), 'pan');
  r.move(pointer('mouse', { buttons: 4, x: 10, y: 5 }), at);
  r.up(pointer('mouse', { buttons: 0, x: 10, y: 5 }), at);
  r.spaceHeld = true;
  assert.equal(r.down(pointer('mouse', { buttons: 1, x: 0, y: 0 }), at), 'pan');
  r.move(pointer('mouse', { x: -3, y: 0 }), at);
  assert.deepEqual(view.pans, [[10, 5], [-3, 0]]);
  assert.equal(records(r).length, 0);
});

test('a second pointer never interleaves with the stroke being drawn', () => {
  const r = new PointerRouter(recordingView());
  r.down(pointer('pen', { id: 1, pressure: 0.4 }), at);
  assert.equal(r.down(pointer('mouse', { id: 2 }), at), 'ignored');
  assert.equal(r.move(pointer('mouse', { id: 2, x: 3 }), at), 'ignored');
  assert.equal(records(r).length, 1);
});

test('pen mode: the first pen seen switches it on, and a palm that lands before the pen then draws nothing', () => {
  const view = recordingView();
  const r = new PointerRouter(view);
  const switched = [];
  r.onPenModeChanged = (on) => switched.push(on);
  r.move(pointer('pen', { id: 1, x: 5, y: 5, buttons: 0 }), at);  // hovering
  assert.equal(r.penMode, true);
  assert.deepEqual(switched, [true]);
  assert.equal(r.down(pointer('touch', { id: 7, x: 50, y: 50 }), at), 'pan', 'the palm lands first');
  r.move(pointer('touch', { id: 7, x: 52, y: 51 }), at);
  assert.equal(r.down(pointer('pen', { id: 1, x: 10, y: 10, pressure: 0.4 }), at), 'draw');
  assert.equal(r.move(pointer('touch', { id: 7, x: 60, y: 60 }), at), 'ignored', 'the palm stops panning under the pen');
  r.move(pointer('pen', { id: 1, x: 20, y: 10, pressure: 0.4 }), at);
  r.up(pointer('pen', { id: 1, x: 20, y: 10, buttons: 0 }), at);
  r.up(pointer('touch', { id: 7, buttons: 0 }), at);
  assert.ok(records(r).every((g) => g.device === Device.Pen), 'no touch record at all');
  assert.deepEqual(view.pans, [[2, 1]]);
});

test('pen mode: the first pen seen cancels a touch stroke in progress, and that finger does nothing more', () => {
  const r = new PointerRouter(recordingView());
  assert.equal(r.down(pointer('touch', { id: 7, x: 0, y: 0 }), at), 'draw');
  r.move(pointer('touch', { id: 7, x: 30, y: 0 }), at);
  r.move(pointer('pen', { id: 1, x: 200, y: 200, buttons: 0 }), at);  // the pen comes near: hover
  assert.equal(r.penMode, true);
  assert.deepEqual(records(r).map((g) => [g.phase, g.device]),
    [[Phase.Down, Device.Touch], [Phase.Move, Device.Touch], [Phase.Cancel, Device.Touch]]);
  assert.equal(r.move(pointer('touch', { id: 7, x: 40, y: 0 }), at), 'ignored');
  assert.equal(r.down(pointer('touch', { id: 8, x: 40, y: 0 }), at), 'ignored', 'until every finger lifts');
  r.up(pointer('touch', { id: 7, buttons: 0 }), at);
  r.up(pointer('touch', { id: 8, buttons: 0 }), at);
  assert.equal(records(r).length, 0);
});

test('pen mode: one finger pans, two fingers still pan and zoom, and no finger ever draws', () => {
  const view = recordingView();
  const r = new PointerRouter(view, { penMode: true, penSeen: true });
  assert.equal(r.down(pointer('touch', { id: 1, x: 0, y: 0 }), at), 'pan');
  assert.equal(r.move(pointer('touch', { id: 1, x: 10, y: 4 }), at), 'pan');
  assert.equal(r.move(pointer('touch', { id: 1, x: 25, y: 4 }), at), 'pan');
  assert.deepEqual(view.pans, [[10, 4], [15, 0]]);
  assert.equal(r.down(pointer('touch', { id: 2, x: 125, y: 4 }), at), 'gesture');
  assert.equal(r.move(pointer('touch', { id: 2, x: 225, y: 4 }), at), 'gesture');
  assert.equal(view.zooms.length, 1);
  assert.equal(view.zooms[0][2], 2, 'the pinch measures from where the first finger is now');
  r.up(pointer('touch', { id: 2, buttons: 0 }), at);
  assert.equal(r.move(pointer('touch', { id: 1, x: 40, y: 4 }), at), 'ignored', 'no pan until all fingers lift');
  r.up(pointer('touch', { id: 1, buttons: 0 }), at);
  assert.equal(records(r).length, 0);
  assert.equal(r.down(pointer('mouse', { id: 9, x: 0, y: 0 }), at), 'draw', 'the mouse still draws');
});

test('pen mode switched off: a finger draws again, and pens seen later leave it off', () => {
  const r = new PointerRouter(recordingView(), { penMode: true, penSeen: true });
  const switched = [];
  r.onPenModeChanged = (on) => switched.push(on);
  r.setPenMode(false);
  r.move(pointer('pen', { id: 1, x: 5, y: 5, buttons: 0 }), at);
  assert.equal(r.penMode, false, 'the animator switched it off: a pen does not switch it on again');
  assert.deepEqual(switched, []);
  assert.equal(r.down(pointer('touch', { id: 7, x: 0, y: 0 }), at), 'draw');
  r.up(pointer('touch', { id: 7, x: 0, y: 0, buttons: 0 }), at);
  assert.deepEqual(records(r).map((g) => [g.phase, g.device]), [[Phase.Down, Device.Touch], [Phase.Up, Device.Touch]]);
  r.down(pointer('touch', { id: 8, x: 0, y: 0 }), at);
  r.setPenMode(true);
  assert.deepEqual(records(r).map((g) => g.phase), [Phase.Down, Phase.Cancel], 'switching it on cancels a finger drawing');
  assert.equal(r.down(pointer('touch', { id: 9, x: 0, y: 0 }), at), 'ignored', 'finger 8 is still down: no new pan');
});

test('a stroke lifted is reported with its device and flags; a cancelled one is not', () => {
  const r = new PointerRouter(recordingView());
  const ended = [];
  r.onStrokeEnd = (s) => ended.push(s);
  r.down(pointer('pen', { id: 1, buttons: 32, pressure: 0.4 }), at);
  r.up(pointer('pen', { id: 1, buttons: 0 }), at);
  r.down(pointer('mouse', { id: 2 }), at);
  r.cancel(pointer('mouse', { id: 2, buttons: 0 }), at);
  assert.deepEqual(ended, [{ device: Device.Pen, flags: FLAG_ERASER_END }]);
});
