import test from 'node:test';
import assert from 'node:assert/strict';

import { Phase, RECORD_SIZE, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

function drawLine(core, x0, y0, x1, y1, n = 30) {
  const q = new RecordQueue();
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, 0.2 + 0.6 * t, 0, 0, i * 4);
  }
  q.push(Phase.Up, 1, 0, x1, y1, 0.8, 0, 0, n * 4 + 4);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the line');
  core.frame();
}

const badFiles = {
  'malformed JSON': '{"format": "inkbetween", "version": 1, "strokes": [',
  'another format': '{"format": "svg", "version": 1}',
  'a newer version': '{"format": "inkbetween", "version": 999999, "strokes": []}',
  'wrong type': '{"format": "inkbetween", "version": 1, "strokes": "many"}',
  'not an object': '[1, 2, 3]',
  'empty text': '',
  'hostile nesting': '['.repeat(100000) + ']'.repeat(100000),
};

for (const [what, text] of Object.entries(badFiles)) {
  test(`loading ${what} returns an error and changes nothing`, async () => {
    const core = await loadCore();
    drawLine(core, 10, 10, 200, 120);
    const before = core.saveProject();
    const revision = core.documentRevision();
    refused(core.loadProject(text));
    assert.equal(core.saveProject(), before);
    assert.equal(core.documentRevision(), revision);
    assert.equal(core.stats().strokes, 1);
    core.dispose();
  });
}

test('a saved project loads back into a fresh module instance unchanged', async () => {
  const a = await loadCore();
  drawLine(a, 10, 10, 200, 120);
  drawLine(a, 30, 200, 300, 40);
  const text = a.saveProject();
  const b = await loadCore();
  assert.deepEqual(b.loadProject(text), { ok: true });
  assert.equal(b.saveProject(), text);
  b.frame();
  assert.equal(b.stats().strokes, 2);
  a.dispose(); b.dispose();
});

test('undo and redo of a stroke go through the bindings', async () => {
  const core = await loadCore();
  drawLine(core, 0, 0, 100, 100);
  assert.equal(core.canUndo(), true);
  assert.deepEqual(core.undo(), { ok: true });
  core.frame();
  assert.equal(core.stats().strokes, 0);
  assert.deepEqual(core.redo(), { ok: true });
  core.frame();
  assert.equal(core.stats().strokes, 1);
  core.dispose();
});

test('stats report the last frame: strokes, draw calls and core time', async () => {
  const core = await loadCore();
  for (let i = 0; i < 40; i++) drawLine(core, 10, 10 + i * 40, 300, 20 + i * 40, 10);
  const s = core.stats();
  assert.equal(s.strokes, 40);
  assert.ok(s.drawCalls >= 1 && s.drawCalls <= 8, `drawCalls ${s.drawCalls}`);
  assert.ok(Number.isFinite(s.coreFrameMs) && s.coreFrameMs >= 0);
  core.dispose();
});

test('pointer batches larger than the wasm buffer grow it', async () => {
  const core = await loadCore();
  drawLine(core, 0, 0, 500, 300, 5000);
  assert.equal(core.stats().strokes, 1);
  assert.ok(core.bufferRecords >= 5002);
  assert.equal(RECORD_SIZE, 9);
  core.dispose();
});
