// Names the core does not know are refusals, like every other refused call: a result
// {ok: false, error} naming what was asked for, and nothing changes (no silent fall-back to
// Linear or to the pen).
import { before, test } from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

test('a key with an unknown interpolation is refused with a message and changes nothing', () => {
  const saved = core.saveProject();
  const revision = core.documentRevision();
  refused(core.setKey('camera', 'zoom', 10, 2, 'tbc', 0, 0, 0), /tbc/);
  assert.equal(core.saveProject(), saved);
  assert.equal(core.documentRevision(), revision);
  // The right spelling is taken and kept as such.
  assert.deepEqual(core.setKey('camera', 'zoom', 10, 2, 'tcb', 0, 0, 0), { ok: true });
  const keys = core.timelineInfo().tracks.flatMap((t) => t.keys);
  assert.deepEqual(keys.map((k) => k.interpolation), ['tcb']);
});

test('an unknown tool is refused with a message and the tool stays', () => {
  ok(core.setTool('select'));
  refused(core.setTool('brush'), /brush/);
  assert.equal(core.getTool(), 'select');
  ok(core.setTool('eraser'));
  assert.equal(core.getTool(), 'eraser');
});
