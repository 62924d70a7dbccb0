// The page's record of how long pen samples wait for their ink (web/src/ink_latency.js): what a
// frame takes, when it is drawn and shown, and the percentiles read from it.
import test from 'node:test';
import assert from 'node:assert/strict';

import { InkLatency, spread } from '../src/ink_latency.js';
import { Phase, RecordQueue } from '../src/records.js';

/// A batch of records with these phases and sample times, as the router hands it over.
function batch(samples) {
  const q = new RecordQueue();
  for (const [phase, time] of samples) q.push(phase, 1, 0, 10, 10, 0.5, 0, 0, time);
  return q.take();
}

/// An InkLatency whose "shown" tasks run when the test says.
function controlled(capacity) {
  const queued = [];
  const latency = new InkLatency(capacity, (f) => queued.push(f));
  return { latency, showAll: () => { while (queued.length) queued.shift()(); } };
}

test('each sample counts from its own time to its frame started, drawn and shown', (t) => {
  const { latency, showAll } = controlled();
  let now = 0;
  t.mock.method(performance, 'now', () => now);
  // One frame started at 20 ms takes samples of 4, 8 and 12 ms, is drawn at 22 and shown at 30.
  latency.taken(batch([[Phase.Down, 4], [Phase.Move, 8], [Phase.Move, 12]]), 20);
  latency.drawn(22, 1.5);
  now = 30;
  showAll();
  const f = latency.figures();
  assert.equal(f.samples, 3);
  assert.equal(f.frames, 1);
  assert.deepEqual(f.shown, { p50: 22, p95: 26, p99: 26, max: 26 });
  assert.equal(f.newest.max, 18, 'the newest sample (12 ms) waited 18 ms');
  assert.deepEqual(f.wait, { p50: 12, p95: 16, p99: 16, max: 16 });
  assert.deepEqual(f.work, { p50: 2, p95: 2, p99: 2, max: 2 });
  assert.deepEqual(f.computing, { p50: 1.5, p95: 1.5, p99: 1.5, max: 1.5 }, 'the core\'s and the panels\' part');
  assert.deepEqual(f.present, { p50: 8, p95: 8, p99: 8, max: 8 });
});

test('predictions and cancels are not ink; a frame without samples records nothing', (t) => {
  const { latency, showAll } = controlled();
  t.mock.method(performance, 'now', () => 50);
  latency.taken(batch([[Phase.Predicted, 1], [Phase.Cancel, 2]]), 10);
  latency.drawn(11);
  latency.taken(batch([]), 20);
  latency.drawn(21);
  showAll();
  assert.deepEqual(latency.figures(), { samples: 0, frames: 0, shown: spread([]), newest: spread([]),
    wait: spread([]), work: spread([]), computing: spread([]), present: spread([]) });
  latency.taken(batch([[Phase.Move, 30], [Phase.Predicted, 31], [Phase.Up, 32]]), 40);
  latency.drawn(41);
  showAll();
  assert.equal(latency.figures().samples, 2);
});

test('a frame not yet shown is left out until it is', (t) => {
  const { latency, showAll } = controlled();
  t.mock.method(performance, 'now', () => 100);
  latency.taken(batch([[Phase.Move, 90]]), 95);
  latency.drawn(96);
  assert.equal(latency.figures().samples, 0);
  showAll();
  assert.equal(latency.figures().samples, 1);
  assert.equal(latency.figures().shown.max, 10);
});

test('only the last `capacity` samples are kept, and a late frame never writes over newer ones', (t) => {
  const { latency, showAll } = controlled(4);
  let now = 0;
  t.mock.method(performance, 'now', () => now);
  latency.taken(batch([[Phase.Move, 0], [Phase.Move, 1], [Phase.Move, 2]]), 5);
  latency.drawn(6);  // shown later, after the next frame has taken the ring round
  latency.taken(batch([[Phase.Move, 10], [Phase.Move, 11], [Phase.Move, 12]]), 15);
  latency.drawn(16);
  now = 20;
  showAll();
  const f = latency.figures();
  assert.equal(f.samples, 4, 'the newest 4 of 6 samples');
  assert.deepEqual([f.shown.p50, f.shown.max], [9, 18], 'samples 2, 10, 11, 12 shown at 20');
  latency.clear();
  assert.equal(latency.figures().samples, 0);
});

test('percentiles are nearest-rank and empty lists give zeros', () => {
  const values = Array.from({ length: 100 }, (_, i) => 100 - i);  // 1..100, unsorted
  assert.deepEqual(spread(values), { p50: 50, p95: 95, p99: 99, max: 100 });
  assert.deepEqual(spread([7]), { p50: 7, p95: 7, p99: 7, max: 7 });
  assert.deepEqual(spread([]), { p50: 0, p95: 0, p99: 0, max: 0 });
});
