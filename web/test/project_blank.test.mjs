// Whether the open project holds work (New, Open and the examples ask only then), judged by the
// whole project through the wasm module, and the project's name read without saving it.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

import { Phase, RecordQueue } from '../src/records.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(800, 600, 1); });

function stroke() {
  const q = new RecordQueue();
  for (let i = 0; i <= 20; i++) q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, 100 + 10 * i, 200, 0.5, 0, 0, 4 * i);
  q.push(Phase.Up, 1, 0, 300, 200, 0.5, 0, 0, 84);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the stroke');
  core.frame();
}

test('a new project is blank; a stroke, a model without sketch strokes or a key are work', () => {
  core.newProject();
  assert.equal(core.projectIsBlank(), true);
  stroke();
  assert.equal(core.projectIsBlank(), false, 'a sketch stroke');
  ok(core.undo(), 'undo');
  assert.equal(core.projectIsBlank(), true, 'undone: nothing left to lose (ids handed out do not count)');

  stroke();
  core.selectAll();
  ok(core.createModel('figure', true), 'a model from the stroke');
  core.frame();
  assert.equal(core.stats().strokes, 0, 'no sketch strokes left');
  assert.equal(core.projectIsBlank(), false, 'a model is work');

  core.newProject();
  ok(core.setKey('camera', 'zoom', 12, 2, 'linear', 0, 0, 0), 'a camera key');
  assert.equal(core.projectIsBlank(), false, 'a key is work');
  core.newProject();
  assert.equal(core.projectIsBlank(), true);
});

test('projectName is the name in the file, read without saving the project', () => {
  const text = readFileSync(resolve(root, 'public/examples/house.inkbetween.json'), 'utf8');
  ok(core.loadProject(text), 'the house example');
  assert.equal(core.projectName(), JSON.parse(text).name);
  assert.equal(core.projectIsBlank(), false);
  core.newProject();
  assert.equal(core.projectName(), 'untitled');
});
