// The tree examples of the File menu (web/tools/make_tree_examples.mjs made them), opened through
// the wasm module as the studio opens them: each is small and opens quickly, its trees are drawn
// with the repository's own drawings (not sticks), and each shows what it is for: the bare tree
// from three sides (fig. 8.8), the leafy one from below and behind in keyed wind, the pine and
// spruce as one skeleton at two levels of detail (fig. 8.11), the oak with the camera round it.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';

import { EXAMPLES } from '../src/project_files.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

const path = (name) => `${root}public/examples/${name}.inkbetween.json`;
export const TREE_EXAMPLES = ['trees-bare', 'trees-leafy', 'trees-pine-spruce', 'trees-oak-orbit'];

/// Opens an example; the trees in it, the repository's roles and the instances of each tree.
function open(name) {
  ok(core.loadProject(readFileSync(path(name), 'utf8')), name);
  const models = core.models();
  const trees = models.filter((m) => m.tree);
  const instances = core.sceneInfo().instances;
  return {
    trees, roles: models.filter((m) => !m.tree).map((m) => core.treeRole(m.id)),
    instancesOf: (id) => instances.filter((i) => i.modelId === id).map((i) => i.id),
  };
}
/// What the camera draws at frame f: the paths' points, flattened.
function drawnAt(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = [];
  for (let i = 0, p; (p = core.drawingPath(i)); i++) out.push(...p.points);
  return out;
}
const value = (object, property, f) => { core.goToFrame(f); return ok(core.propertyValue(object, property)); };

for (const name of TREE_EXAMPLES) {
  test(`${name}: in the File menu, under 1 MB, opened in under a second and drawn, with the repository's drawings`, () => {
    assert.ok(EXAMPLES.some((e) => e.url === `examples/${name}.inkbetween.json`), 'listed');
    const bytes = statSync(path(name)).size;
    assert.ok(bytes < 1_000_000, `${bytes} bytes`);
    const text = readFileSync(path(name), 'utf8');
    const t0 = performance.now();
    ok(core.loadProject(text));
    const opened = performance.now() - t0;
    core.setCameraView(true);
    core.goToFrame(0);
    core.frame();
    const drawn = performance.now() - t0 - opened;
    assert.ok(opened < 1000, `opened in ${opened.toFixed(0)} ms`);
    // The first frame grows the trees and draws thousands of strokes: 0.1-0.8 s on an idle
    // machine of the project's kind, more under load (docs/trees.md, "Examples").
    assert.ok(drawn < 3000, `its first frame drawn in ${drawn.toFixed(0)} ms`);
    const { trees, roles } = open(name);
    assert.ok(trees.length >= 1, 'has a tree');
    assert.ok(roles.includes('branch'), 'its repository has branch drawings');
    for (const t of trees) {
      const info = ok(core.treeInfo(t.id));
      assert.equal(info.sticks, false, `${t.name} is drawn with the animator's branches`);
      assert.ok(info.branches > 30, `${t.name}: ${info.branches} branches`);
    }
  });
}

test('trees-bare: one bare tree seen regular, from the side and from above (fig. 8.8)', () => {
  const { trees, roles, instancesOf } = open('trees-bare');
  assert.equal(trees.length, 1);
  assert.ok(!roles.includes('foliage'), 'bare: no foliage in the repository');
  const views = instancesOf(trees[0].id).map((i) => [value(i, 'yaw', 0), value(i, 'pitch', 0)]);
  assert.deepEqual(views, [[0, 0], [90, 0], [0, 90]]);
  assert.notDeepEqual(drawnAt(0), drawnAt(40), 'the trees turn');
});

test('trees-leafy: a leafy tree from below and from behind, the wind keyed to rise and fall', () => {
  const { trees, roles, instancesOf } = open('trees-leafy');
  assert.ok(roles.includes('foliage'));
  const [below, behind] = instancesOf(trees[0].id);
  assert.ok(value(below, 'pitch', 0) < -30, 'seen from below');
  assert.equal(value(behind, 'yaw', 0), 180, 'seen from behind');
  const wind = [0, 30, 71].map((f) => value(below, 'tree:wind.strength', f));
  assert.ok(wind[0] < 1 && wind[1] > 10 && wind[2] < wind[1], `calm, a gust, dying down: ${wind}`);
  // Coherent: in the gust, a frame differs from the next less than from ten frames on.
  const step = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
  const [a, b, c] = [28, 29, 38].map(drawnAt);
  assert.equal(a.length, b.length, 'the same strokes frame to frame');
  assert.ok(step(a, b) > 0, 'the wind moves the tree');
  assert.ok(step(a, b) < step(a, c), 'smoothly');
});

test('trees-pine-spruce: one skeleton, the pine as its global outline, the spruce every element (fig. 8.11)', () => {
  const { trees, instancesOf } = open('trees-pine-spruce');
  assert.equal(trees.length, 1, 'one skeleton');
  const [pine, spruce] = instancesOf(trees[0].id);
  assert.deepEqual([value(pine, 'tree:detail', 0), value(spruce, 'tree:detail', 0)], [0, 2]);
});

test('trees-oak-orbit: an oak, the camera orbiting it once', () => {
  const { trees } = open('trees-oak-orbit');
  assert.equal(ok(core.treeInfo(trees[0].id)).preset, 'oak');
  const yaws = [0, 36, 71].map((f) => value('camera', 'yaw', f));
  assert.ok(Math.abs(yaws[2] - yaws[0]) >= 350, `the camera goes round: ${yaws}`);
  // The tree stays in the middle of the field all the way round (the field is 0..1280 px).
  for (const f of [0, 12, 24, 36, 48, 60, 71]) {
    const xs = drawnAt(f).filter((_, k) => k % 2 === 0);
    assert.ok(xs.length > 0, `frame ${f}: the oak is drawn`);
    const [lo, hi] = xs.reduce(([a, b], x) => [Math.min(a, x), Math.max(b, x)], [Infinity, -Infinity]);
    const middle = (lo + hi) / 2;
    assert.ok(Math.abs(middle - 640) < 120, `frame ${f}: the oak's middle at ${Math.round(middle)} px`);
  }
  assert.notDeepEqual(drawnAt(0), drawnAt(18));
});
