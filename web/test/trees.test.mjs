// Every trees binding (wasm/bind_trees.cpp) on the built module: the shapes the Trees panel
// reads, accepted and refused, and a tree surviving save and open.
import test from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

test('treePresets lists the five presets with a name and a source each', async () => {
  const core = await loadCore();
  const presets = core.treePresets();
  assert.deepEqual(presets.map((p) => p.id), ['deciduous', 'pine', 'spruce', 'oak', 'bush']);
  for (const p of presets) {
    assert.equal(typeof p.name, 'string');
    assert.ok(p.source.length > 0, p.id);
  }
  core.dispose();
});

test('addTree makes a tree model and an instance; treeInfo reports it', async () => {
  const core = await loadCore();
  const id = ok(core.addTree('pine'));
  assert.match(id, /^m\d+$/);
  const info = ok(core.treeInfo(id));
  const fields = ['preset', 'rules', 'seed', 'depth', 'rulesDepth', 'open', 'foliageOrder', 'trunkWidth', 'tipWidth',
    'widthExponent', 'foliageScale', 'detail', 'windStrength', 'windDirection', 'windGusts', 'branches', 'modules',
    'oldestAge', 'highestOrder', 'repositoryBranches', 'repositoryFoliage', 'sticks'];
  for (const f of fields) assert.ok(f in info, f);
  assert.equal(info.preset, 'pine');
  assert.equal(info.seed, '1');
  assert.equal(info.branches, 1023);
  assert.equal(info.sticks, true);
  assert.equal(info.detail, 2);
  const models = core.models();
  assert.deepEqual(models.map((m) => [m.id, m.tree, m.treeRole]), [[id, true, 'none']]);
  assert.equal(core.canUndo(), true);
  ok(core.undo(), 'adding a tree is one undo step');
  assert.deepEqual(core.models(), []);
  assert.deepEqual(core.sceneInfo().instances, []);
  refused(core.addTree('palm'), /no tree preset "palm"/);
  refused(core.treeInfo('m999'), /no model m999/);
  core.dispose();
});

test('setTreeRules: {ok} or {ok: false, error, line, column}, the last good rules kept', async () => {
  const core = await loadCore();
  const id = ok(core.addTree('oak'));
  const good = ok(core.treeInfo(id)).rules;
  const bad = core.setTreeRules(id, 'axiom: A\np1: A -> F(1,2,3)');
  assert.equal(bad.ok, false);
  assert.equal(bad.line, 2);
  assert.equal(bad.column, 10);
  assert.match(bad.error, /^line 2, column 10: /);
  assert.equal(ok(core.treeInfo(id)).rules, good);
  const limit = core.setTreeRules(id, 'depth: 40\naxiom: F\nF -> F F');
  assert.equal(limit.ok, false);
  assert.equal(limit.line, 0);
  assert.match(limit.error, /limit/);
  assert.deepEqual(core.setTreeRules(id, 'axiom: F [ +F ] F'), { ok: true });
  assert.equal(ok(core.treeInfo(id)).branches, 3);
  core.dispose();
});

test('setTreeSettings takes any subset, checks each value and refuses the rest', async () => {
  const core = await loadCore();
  const id = ok(core.addTree('bush'));
  ok(core.setTreeSettings(id, { depth: 5, foliageOrder: 1, trunkWidth: 20, tipWidth: 1, widthExponent: 2,
    foliageScale: 0.5, detail: 0, windStrength: 10, windDirection: 45, windGusts: 1.5 }));
  let info = ok(core.treeInfo(id));
  assert.deepEqual([info.depth, info.foliageOrder, info.trunkWidth, info.detail, info.windGusts], [5, 1, 20, 0, 1.5]);
  ok(core.setTreeSettings(id, { seed: '18446744073709551615' }));
  assert.equal(ok(core.treeInfo(id)).seed, '18446744073709551615');
  ok(core.setTreeSettings(id, { seed: 42 }));
  assert.equal(ok(core.treeInfo(id)).seed, '42');
  refused(core.setTreeSettings(id, { depth: NaN }), /depth .* must be a number/);
  refused(core.setTreeSettings(id, { trunkWidth: 1e308 }), /0 to 10000/);
  refused(core.setTreeSettings(id, { depth: -3 }), /-1 to 100/);
  refused(core.setTreeSettings(id, { seed: 'abc' }), /a seed is a whole number/);
  refused(core.setTreeSettings(id, { depth: 'deep' }), /settings.depth must be a number, not text/);
  refused(core.setTreeSettings(id, { size: 3 }), /no tree setting size/);
  refused(core.setTreeSettings(id, { open: { nothing: 1 } }), /nothing/);
  refused(core.setTreeSettings(id, 7), /must be an object/);
  refused(core.setTreeSettings(id, {}), /no tree setting given/);
  info = ok(core.treeInfo(id));
  assert.equal(info.depth, 5, 'refusals changed nothing');
  core.dispose();
});

test('newTreeSeed, setTreeRole and treeRole; a tree is no repository element', async () => {
  const core = await loadCore();
  const model = ok(core.createModel('branch', false));
  const id = ok(core.addTree('deciduous'));
  const seed = ok(core.newTreeSeed(id));
  assert.match(seed, /^\d+$/);
  assert.equal(ok(core.treeInfo(id)).seed, seed);
  assert.equal(core.treeRole(model), 'none');
  ok(core.setTreeRole(model, 'branch'));
  assert.equal(core.treeRole(model), 'branch');
  const info = ok(core.treeInfo(id));
  assert.equal(info.repositoryBranches, 1);
  assert.equal(info.sticks, false);
  refused(core.setTreeRole(id, 'foliage'), /a tree cannot be an element of the tree repository/);
  refused(core.setTreeRole(model, 'trunk'), /'none', 'branch' or 'foliage'/);
  refused(core.newTreeSeed(model), /is not a tree/);
  assert.equal(core.treeRole('m999'), 'none');
  core.dispose();
});

test('a tree, its role and its keys survive save and open', async () => {
  const core = await loadCore();
  const model = ok(core.createModel('leaf', false));
  ok(core.setTreeRole(model, 'foliage'));
  const id = ok(core.addTree('spruce'));
  ok(core.setTreeSettings(id, { windStrength: 12.5, detail: 1 }));
  const instance = core.sceneInfo().instances.find((i) => i.modelId === id).id;
  ok(core.setValue(instance, 'tree:wind.strength', 30, true));
  const text = core.saveProject();
  assert.match(text, /"version":11,/);
  const other = await loadCore();
  ok(other.loadProject(text));
  assert.deepEqual(ok(other.treeInfo(id)), ok(core.treeInfo(id)));
  assert.equal(other.treeRole(model), 'foliage');
  assert.equal(ok(other.propertyValue(instance, 'tree:wind.strength')), 30);
  assert.equal(ok(other.propertyValue(instance, 'tree:detail')), 1);
  core.dispose();
  other.dispose();
});
