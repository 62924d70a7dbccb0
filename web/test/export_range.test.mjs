// Frame ranges, progress text and file names of File -> Export (web/src/export/frame_range.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { fileStem, parseFrameRange, progressText, sequenceName } from '../src/export/frame_range.js';

test('a frame range is A-B, N, or empty for the whole timeline', () => {
  assert.deepEqual(parseFrameRange('', 72), { from: 0, to: 71 });
  assert.deepEqual(parseFrameRange(' 0-47 ', 96), { from: 0, to: 47 });
  assert.deepEqual(parseFrameRange('48 - 95', 96), { from: 48, to: 95 });
  assert.deepEqual(parseFrameRange('12', 24), { from: 12, to: 12 });
});

test('ranges off the timeline, backwards or misspelt are refused with why', () => {
  assert.match(parseFrameRange('0-72', 72).error, /frame 72 is past the last frame \(71\)/);
  assert.match(parseFrameRange('9-3', 72).error, /runs backwards/);
  assert.match(parseFrameRange('-3', 72).error, /"A-B" or "N"/);
  assert.match(parseFrameRange('1.5', 72).error, /"A-B" or "N"/);
  assert.match(parseFrameRange('all', 72).error, /not "all"/);
});

test('progress says frame k of n and the time left from the pace so far', () => {
  assert.equal(progressText(0, 10, 0), 'frame 0 of 10');
  assert.equal(progressText(5, 10, 2000), 'frame 5 of 10, about 2 s left');
  assert.equal(progressText(10, 10, 4000), 'frame 10 of 10');
});

test('file names are safe and frame numbers sort', () => {
  assert.equal(fileStem('house / orbit: v2'), 'house _ orbit_ v2');
  assert.equal(fileStem(''), 'untitled');
  assert.equal(sequenceName('house', 7, 'png'), 'house_0007.png');
  assert.ok(sequenceName('a', 10, 'png') > sequenceName('a', 9, 'png'));
});
