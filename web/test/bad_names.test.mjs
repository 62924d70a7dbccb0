// Names the core does not know are refusals, like every other refused call: false and a
// message in lastError(), and nothing changes (no silent fall-back to Linear or to the pen).
import { before, test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

test('a key with an unknown interpolation is refused with a message and changes nothing', () => {
  const saved = core.saveProject();
  const revision = core.documentRevision();
  assert.equal(core.setKey('camera', 'zoom', 10, 2, 'tbc', 0, 0, 0), false);
  assert.match(core.lastError(), /tbc/);
  assert.equal(core.saveProject(), saved);
  assert.equal(core.documentRevision(), revision);
  // The right spelling is taken and kept as such.
  assert.equal(core.setKey('camera', 'zoom', 10, 2, 'tcb', 0, 0, 0), true);
  assert.equal(core.lastError(), '');
  const keys = core.timelineInfo().tracks.flatMap((t) => t.keys);
  assert.deepEqual(keys.map((k) => k.interpolation), ['tcb']);
});

test('an unknown tool is refused with a message and the tool stays', () => {
  assert.equal(core.setTool('select'), true);
  assert.equal(core.setTool('brush'), false);
  assert.match(core.lastError(), /brush/);
  assert.equal(core.getTool(), 'select');
  assert.equal(core.setTool('eraser'), true);
  assert.equal(core.getTool(), 'eraser');
});
