// The playhead through the wasm module: the cases of the page's old playback and go-to-key
// arithmetic (web/src/playback.js's before the core took it over) that the native tests
// (native_tests/studio/playhead_test.cpp, studio_timeline_test.cpp) do not check: another frame
// rate, a loop wrapping exactly onto frame 0, a tick after playback stopped by itself, keys on
// several tracks and the first key's "previous" staying put.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

test('at 30 fps playback advances 30 frames a second', async () => {
  const core = await loadCore();
  ok(core.setFps(30));
  core.play(0);
  assert.equal(core.tick(1000), true);
  assert.equal(core.currentFrame(), 30);
  core.dispose();
});

test('with loop, one whole pass wraps exactly onto frame 0, and later frames wrap the same way', async () => {
  const core = await loadCore();
  ok(core.setFps(24));
  ok(core.setFrameCount(24));
  core.setLoop(true);
  core.play(0);
  core.tick(500);
  assert.equal(core.currentFrame(), 12);
  assert.equal(core.tick(1000), true, 'still playing');
  assert.equal(core.currentFrame(), 0);
  core.tick(1250);
  assert.equal(core.currentFrame(), 6);
  core.dispose();
});

test('without loop playback stops on the last frame; ticks after that change nothing; played again it starts at 0', async () => {
  const core = await loadCore();
  ok(core.setFps(24));
  ok(core.setFrameCount(24));
  core.setLoop(false);
  core.goToFrame(20);
  core.play(0);
  assert.equal(core.tick((1000 / 24) * 2), true);
  assert.equal(core.currentFrame(), 22);
  assert.equal(core.tick(10000), false, 'stopped by itself');
  assert.equal(core.currentFrame(), 23);
  assert.equal(core.playing(), false);
  const revision = core.snapshotRevision();
  assert.equal(core.tick(20000), false);
  assert.equal(core.currentFrame(), 23, 'a tick after the end moves nothing');
  assert.equal(core.snapshotRevision(), revision, 'and changes nothing the panels show');
  core.play(30000);
  assert.equal(core.playing(), true);
  core.tick(30001);
  assert.equal(core.currentFrame(), 0, 'played at the end: from frame 0');
  core.dispose();
});

test('previous and next key look at every track, skip the current frame and stay put at the ends', async () => {
  const core = await loadCore();
  // Key frames 23, 0, 12 and 12 again, on two tracks.
  ok(core.setKey('camera', 'zoom', 23, 2, 'linear', 0, 0, 0));
  ok(core.setKey('camera', 'zoom', 12, 1.5, 'linear', 0, 0, 0));
  ok(core.setKey('camera', 'position.x', 0, 0, 'linear', 0, 0, 0));
  ok(core.setKey('camera', 'position.x', 12, 40, 'linear', 0, 0, 0));
  const from = (frame, direction) => { core.goToFrame(frame); return core.goToKey(direction); };
  assert.equal(from(12, 1), 23);
  assert.equal(from(12, -1), 0);
  assert.equal(from(5, 1), 12);
  assert.equal(from(23, 1), 23, 'no key after the last');
  assert.equal(from(0, -1), 0, 'no key before the first');
  assert.equal(core.currentFrame(), 0);
  core.dispose();
});
