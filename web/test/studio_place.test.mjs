// The place kept across a reload (web/src/studio_place.js): what is kept, what is read back
// from a tampered store, and that going back skips whatever the restored project lacks.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { PlaceKeeper, placeOf, readPlace, returnTo, writePlace } from '../src/studio_place.js';

class MemoryStorage {
  constructor() { this.items = new Map(); this.writes = 0; }
  getItem(k) { return this.items.has(k) ? this.items.get(k) : null; }
  setItem(k, v) { this.items.set(k, String(v)); this.writes++; }
}

const state = (over = {}) => ({
  selection: { sliders: { model: 'm1', coords: [30, -10, 0.5], editing: '', nearest: 'x1' } },
  playhead: { frame: 12, playing: false, cameraView: false },
  document: { models: [{ id: 'm1', channels: [{ id: 'yaw' }, { id: 'pitch' }, { id: 'smile' }] }] },
  ...over,
});

test('the place names the model, its sliders by channel id, the frame and the camera view', () => {
  assert.deepEqual(placeOf(state()), { model: 'm1', channels: { yaw: 30, pitch: -10, smile: 0.5 }, frame: 12, cameraView: false });
  assert.deepEqual(placeOf(state({ selection: { sliders: { model: '', coords: [] } } })),
    { model: '', channels: {}, frame: 12, cameraView: false });
});

test('a stored place reads back; a broken or tampered one reads as none or loses its bad values', () => {
  const storage = new MemoryStorage();
  assert.equal(readPlace(storage), null, 'nothing stored');
  writePlace(placeOf(state()), storage);
  assert.deepEqual(readPlace(storage), placeOf(state()));
  storage.setItem('inkbetween.place', '{not json');
  assert.equal(readPlace(storage), null);
  storage.setItem('inkbetween.place', JSON.stringify({ model: 7 }));
  assert.equal(readPlace(storage), null, 'a model that is not a name');
  storage.setItem('inkbetween.place', JSON.stringify({ model: 'm1', channels: { yaw: 'x', pitch: 5 }, frame: 'NaN', cameraView: 'yes' }));
  assert.deepEqual(readPlace(storage), { model: 'm1', channels: { pitch: 5 }, frame: 0, cameraView: false });
  const refusing = { getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('full'); } };
  assert.equal(readPlace(refusing), null);
  writePlace(placeOf(state()), refusing);  // does not throw
});

/// A core that records the calls going back makes, knowing the models in `models`.
function fakeCore(models) {
  const calls = [];
  return {
    calls,
    modelInfo: (id) => (models.includes(id) ? { id } : null),
    selectModel: (id) => { calls.push(['selectModel', id]); return { ok: true }; },
    setChannel: (id, v) => { calls.push(['setChannel', id, v]); return { ok: true }; },
    goToFrame: (f) => { calls.push(['goToFrame', f]); return f; },
    setCameraView: (on) => { calls.push(['setCameraView', on]); },
  };
}

test('going back selects the model, sets its sliders, then the frame and the camera view last', () => {
  const core = fakeCore(['m1']);
  returnTo({ ...placeOf(state()), cameraView: true }, core);
  assert.deepEqual(core.calls, [['selectModel', 'm1'], ['setChannel', 'yaw', 30], ['setChannel', 'pitch', -10],
    ['setChannel', 'smile', 0.5], ['goToFrame', 12], ['setCameraView', true]]);
});

test('a model the restored project lacks is left out; the frame still comes back', () => {
  const core = fakeCore(['m2']);
  returnTo(placeOf(state()), core);
  assert.deepEqual(core.calls, [['goToFrame', 12]]);
  const none = fakeCore([]);
  returnTo(null, none);
  assert.deepEqual(none.calls, []);
});

test('the keeper writes when the selection or playhead moved, not during playback, not twice the same', () => {
  const storage = new MemoryStorage();
  const keeper = new PlaceKeeper(storage);
  let listener = null;
  keeper.bind({ onFrame: (f) => { listener = f; } });
  listener(state(), new Set(['tools']));
  assert.equal(storage.writes, 0, 'nothing the place shows moved');
  listener(state(), new Set(['selection']));
  assert.equal(storage.writes, 1);
  listener(state(), new Set(['playhead']));
  assert.equal(storage.writes, 1, 'the same place is not written again');
  listener(state({ playhead: { frame: 13, playing: true, cameraView: true } }), new Set(['playhead']));
  assert.equal(storage.writes, 1, 'not while playing');
  listener(state({ playhead: { frame: 20, playing: false, cameraView: true } }), new Set(['playhead']));
  assert.equal(storage.writes, 2, 'the frame playback stopped on');
  assert.equal(readPlace(storage).frame, 20);
});
