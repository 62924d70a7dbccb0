// The Trees section's rules without a page (web/src/tree_text.js): which tree it shows, where a
// rule error puts the caret, how errors, keyed values and counts read.
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { caretOffset, countsText, DETAIL_NAMES, keyedText, repositoryText, ruleErrorText, TREE_KEYED, treeInView } from '../src/tree_text.js';

const models = [{ id: 'm1', tree: false }, { id: 't1', tree: true }, { id: 't2', tree: true }];
const instances = [{ id: 'i1', modelId: 'm1' }, { id: 'i2', modelId: 't1' }, { id: 'i3', modelId: 't2' }, { id: 'i4', modelId: 't2' }];

test('the tree in view: the selected tree model, with the timeline instance when it is of that tree', () => {
  assert.deepEqual(treeInView(models, instances, 't2', 'i4'), { modelId: 't2', instanceId: 'i4' });
  assert.deepEqual(treeInView(models, instances, 't2', 'i1'), { modelId: 't2', instanceId: 'i3' }, 'its first instance');
  assert.deepEqual(treeInView(models, instances, 'm1', 'i2'), { modelId: 't1', instanceId: 'i2' }, 'the timeline instance\'s tree');
  assert.equal(treeInView(models, instances, 'm1', 'i1'), null, 'no tree in view');
  assert.equal(treeInView(models, instances, '', ''), null);
  assert.deepEqual(treeInView(models, [], 't1', ''), { modelId: 't1', instanceId: '' }, 'a tree without instances');
  assert.equal(treeInView(models, instances, 'gone', 'gone'), null);
});

test('the caret goes to the error\'s line and column, counted in characters', () => {
  const text = 'axiom: A\nA -> F[+A]\nB ->> C';
  assert.equal(caretOffset(text, 1, 1), 0);
  assert.equal(caretOffset(text, 2, 1), 9);
  assert.equal(text.slice(caretOffset(text, 3, 5)), '> C', 'line 3, column 5');
  assert.equal(caretOffset(text, 3, 99), text.length, 'past the line\'s end: its end');
  assert.equal(caretOffset(text, 99, 1), text.lastIndexOf('\n') + 1, 'past the last line: the last line');
  assert.equal(caretOffset(text, NaN, -3), 0, 'nonsense: the start');
  // A character outside the BMP is one column for the reader and two UTF-16 units in a textarea.
  const wide = 'A → 𝔉 x';
  assert.equal(wide.slice(caretOffset(wide, 1, 7)), 'x');
  assert.equal(caretOffset('', 1, 1), 0);
});

test('an error reads "line L, column C: message", once', () => {
  assert.equal(ruleErrorText({ error: 'compare with ==, not =', line: 3, column: 14 }), 'line 3, column 14: compare with ==, not =');
  assert.equal(ruleErrorText({ error: 'line 3, column 14: compare with ==, not =', line: 3, column: 14 }),
    'line 3, column 14: compare with ==, not =', 'the core\'s own position is not repeated');
  assert.equal(ruleErrorText({ error: 'the rules do not grow a branch', line: 0, column: 0 }), 'the rules do not grow a branch',
    'no position: the message alone');
  assert.equal(ruleErrorText({}), 'the rules could not be read');
});

test('keyed values read in the animator\'s words, with their ranges', () => {
  const detail = TREE_KEYED.find((r) => r.property === 'tree:detail');
  assert.deepEqual([0, 1, 2].map((v) => keyedText(detail, v)), DETAIL_NAMES);
  assert.equal(keyedText(detail, 1.4), 'Per branch', 'stepped: rounded');
  assert.equal(keyedText(detail, 7), 'Every element', 'clamped');
  const strength = TREE_KEYED.find((r) => r.property === 'tree:wind.strength');
  assert.equal(keyedText(strength, 12.25), '12.25°');
  assert.equal(keyedText(strength, NaN), '—');
  assert.deepEqual(TREE_KEYED.map((r) => r.property), ['tree:detail', 'tree:wind.strength', 'tree:wind.direction', 'tree:wind.gusts']);
  for (const r of TREE_KEYED) assert.ok(r.min < r.max && r.step > 0 && r.info, r.property);
});

test('counts, and the sticks note only when the tree is drawn as sticks', () => {
  assert.equal(countsText({ branches: 1457, oldestAge: 13, highestOrder: 6 }), '1,457 branches · oldest age 13 · highest order 6');
  assert.equal(countsText({ branches: 1, oldestAge: 1, highestOrder: 0 }), '1 branch · oldest age 1 · highest order 0');
  const bare = repositoryText({ repositoryBranches: 0, repositoryFoliage: 0, sticks: true });
  assert.equal(bare.line, 'Repository: 0 branch drawings, 0 foliage drawings');
  assert.match(bare.note, /Draw a branch as a model and mark it Branch in the Model panel/);
  const drawn = repositoryText({ repositoryBranches: 2, repositoryFoliage: 1, sticks: false });
  assert.equal(drawn.line, 'Repository: 2 branch drawings, 1 foliage drawing');
  assert.equal(drawn.note, '');
});
