// Cartoon trees in the browser, as an animator makes one (docs/trees.md, docs/ui.md "Trees"):
// Add tree from the Trees section and see it drawn as sticks; break its rules and see the error
// with its line and column, the caret put there, the tree kept; fix them and see it grow again;
// draw a branch model with the pen (two side strokes), mark it Branch in the Models section and
// see the tree redrawn with it; key the wind at two frames from the Trees section's sliders and
// scrub between them; reload (the autosave) and find the rules, the keys and the role kept.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, inkCount, line, startStudio } from './support/studio_page.mjs';
import { shot } from './support/layout_checks.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const click = async (testId) => { await page.getByTestId(testId).click(); await studio.settle(); };
const treeInfo = () => studio.call((ib) => ib.treeInfo());
const cameraView = async (on) => {
  if ((await page.getByTestId('tl-camera-view').getAttribute('aria-pressed')) !== String(on)) await click('tl-camera-view');
};
/// Dark pixels of the canvas (the tree's lines; the camera view dims the paper outside its field
/// to a light grey, above the threshold).
const treeInk = (img) => inkCount(img, 0, 0, img.width, img.height, 150);

let treeId = '', instanceId = '', sticks = null, fixedRules = '';

test('Add tree: a tree model and an instance on the paper, drawn as sticks while the repository has no branch', async () => {
  await cameraView(true);
  const empty = await studio.pixels();
  await studio.openSection('trees');
  await page.getByTestId('tree-preset-add').selectOption('deciduous');
  await click('tree-add');
  const info = await treeInfo();
  assert.ok(info, 'the Trees section shows the new tree');
  assert.equal(info.preset, 'deciduous');
  assert.ok(info.branches > 50, `${info.branches} branches`);
  assert.equal(info.sticks, true);
  treeId = await studio.call((ib) => ib.selectedModel());
  instanceId = (await studio.call((ib) => ib.snapshot().document.scene.instances)).find((i) => i.modelId === treeId)?.id;
  assert.ok(instanceId, 'its instance is in the scene');
  assert.match(await page.getByTestId('tree-counts').textContent(), new RegExp(`${info.branches.toLocaleString('en')} branches`));
  assert.match(await page.getByTestId('tree-sticks').textContent(), /Draw a branch as a model and mark it Branch/);
  assert.equal(await page.getByTestId('tree-sticks').isVisible(), true);
  assert.equal(await page.getByTestId('tree-rules').inputValue(), info.rules);
  await cameraView(true);
  sticks = await studio.pixels();
  const ink = treeInk(sticks);
  assert.ok(ink - treeInk(empty) > 2000, `the tree's sticks show: ${ink} dark pixels (the empty camera view ${treeInk(empty)})`);
  await shot(studio, 'trees-1-sticks');
});

test('broken rules: "line L, column C: message" under the box, the caret there, the tree kept; fixed rules grow it again', async () => {
  const { rules: good, branches: branchesBefore } = await treeInfo();
  const lines = good.split('\n');
  const at = lines.findIndex((l) => l.includes('->'));
  assert.ok(at >= 0, 'the preset has a rule');
  const broken = [...lines.slice(0, at), `${lines[at]} ) (`, ...lines.slice(at + 1)].join('\n');
  await page.getByTestId('tree-rules').fill(broken);
  await click('tree-rules-apply');
  const error = await page.getByTestId('tree-rules-error').textContent();
  const m = /^line (\d+), column (\d+): (.+)/.exec(error);
  assert.ok(m, `the error says where: ${error}`);
  assert.equal(+m[1], at + 1, 'on the line that was broken');
  assert.equal(await page.getByTestId('tree-rules-error').isVisible(), true);
  const caret = await page.getByTestId('tree-rules').evaluate((t) => [t.selectionStart, t.selectionEnd, document.activeElement === t]);
  const lineStart = lines.slice(0, at).reduce((n, l) => n + l.length + 1, 0);
  assert.deepEqual(caret, [lineStart + +m[2] - 1, lineStart + +m[2] - 1, true], 'the caret at the line and column, in the box');
  assert.equal((await treeInfo()).rules, good, 'the tree keeps its last good rules');
  assert.equal(differingPixels(await studio.pixels(), sticks), 0, 'and looks as it did');
  await shot(studio, 'trees-2-rule-error');

  // Fixed, and grown a step less deep: the tree grows again, smaller.
  fixedRules = good.replace(/depth: *(\d+)/, (_, d) => `depth: ${+d - 1}`);
  assert.notEqual(fixedRules, good, 'the preset states its depth');
  await page.getByTestId('tree-rules').fill(fixedRules);
  await click('tree-rules-apply');
  assert.equal(await page.getByTestId('tree-rules-error').isVisible(), false, 'the error is gone');
  const fixed = await treeInfo();
  assert.equal(fixed.rules, fixedRules);
  assert.ok(fixed.branches < branchesBefore, `fewer branches: ${fixed.branches} < ${branchesBefore}`);
  assert.match(await page.getByTestId('tree-counts').textContent(), new RegExp(`^${fixed.branches.toLocaleString('en')} branches`));
  const grown = await studio.pixels();
  assert.ok(differingPixels(grown, sticks) > 200, 'the tree is redrawn from the new rules');
  sticks = grown;
});

test('a branch drawn with the pen and marked Branch in the Models section: the tree is drawn with it', async () => {
  await cameraView(false);
  await click('tool-select');  // the rule box has the keys: the rail's buttons choose tools
  await studio.openSection('models');
  await click('model-new');
  const branchId = await studio.call((ib) => ib.snapshot().selection.selectedModel);
  assert.notEqual(branchId, treeId);
  await studio.openSection('pose');
  await click('extreme-create');
  await click('tool-pen');
  await studio.call((ib) => ib.setBrush({ color: '#3a2717', minWidth: 2, maxWidth: 3, fillClosed: false }));
  // Two side lines, foot at the bottom, drawn upright a little apart, slightly wavy.
  const side = (x0, x1) => line([x0, 460], [x1, 220], 40).map((p, i) => ({ ...p, x: p.x + 2 * Math.sin(i / 6) }));
  await studio.stroke(side(330, 340));
  await studio.stroke(side(370, 360));
  const drawn = await studio.call((ib, id) => ib.modelInfo(id).extremes[0].curves, branchId);
  assert.equal(drawn, 2, 'two side strokes in the branch\'s extreme');
  await click('tool-select');
  await studio.openSection('models');
  await page.getByTestId('model-tree-role').selectOption('branch');
  await studio.settle();
  assert.equal(await studio.call((ib, id) => ib.treeRole(id), branchId), 'branch');

  await page.getByTestId(`model-${treeId}`).click();
  await cameraView(true);
  const info = await treeInfo();
  assert.equal(info.repositoryBranches, 1);
  assert.equal(info.sticks, false);
  assert.equal(await page.getByTestId('tree-sticks').isVisible(), false, 'no sticks note');
  const withBranch = await studio.pixels();
  assert.ok(differingPixels(withBranch, sticks) > 200, 'drawn with the animator\'s branch, not sticks');
  assert.ok(treeInk(withBranch) > 400, 'and still there');
  sticks = withBranch;
  await shot(studio, 'trees-3-drawn-branch');
});

test('the wind keyed at two frames from the Trees section: scrubbing between them sways the tree', async () => {
  await studio.openSection('trees');
  await studio.call((ib) => ib.goToFrame(0));
  const slider = page.getByTestId('tree-slider-wind-strength');
  await slider.focus();
  await page.keyboard.press('Home');
  await click('tree-key-wind-strength');
  await studio.call((ib) => ib.goToFrame(20));
  await slider.focus();
  for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');  // 0.5° a step
  await click('tree-key-wind-strength');
  const track = (await studio.call((ib) => ib.timeline())).tracks.find((t) => t.object === instanceId && t.property === 'tree:wind.strength');
  assert.deepEqual(track?.keys.map((k) => [k.frame, k.value]), [[0, 0], [20, 20]], 'keys at frames 0 and 20');
  assert.equal(await page.getByTestId('tree-value-wind-strength').textContent(), '20°');

  await studio.call((ib) => ib.goToFrame(0));
  const calm = await studio.pixels();
  const values = [];
  const frames = [];
  for (const f of [5, 10, 15, 20]) {
    await studio.call((ib, n) => ib.goToFrame(n), f);
    values.push(+(await page.getByTestId('tree-value-wind-strength').textContent()).replace('°', ''));
    frames.push(await studio.pixels());
  }
  assert.ok(values.every((v, i) => v > (values[i - 1] ?? 0) && v <= 20), `the strength rises between the keys: ${values}`);
  assert.ok(differingPixels(frames[3], calm) > 100, 'in the wind the tree is not where it was in the calm');
  await shot(studio, 'trees-4-wind');
  // Coherent: the next frame differs less from a frame than the calm does.
  assert.ok(differingPixels(frames[3], frames[2]) < differingPixels(frames[3], calm), 'frame to frame the sway is smooth');
});

test('reloaded (the autosave): the rules, the wind keys, the branch role and the picture are kept', async () => {
  await studio.call((ib) => ib.goToFrame(20));
  const before = await studio.pixels();
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.openSection('models');
  await page.getByTestId(`model-${treeId}`).click();
  await studio.call((ib) => ib.goToFrame(20));
  await cameraView(true);
  await studio.openSection('trees');
  const info = await treeInfo();
  assert.equal(info.rules, fixedRules, 'the fixed rules');
  assert.equal(await page.getByTestId('tree-rules').inputValue(), fixedRules);
  assert.equal(info.repositoryBranches, 1);
  const track = (await studio.call((ib) => ib.timeline())).tracks.find((t) => t.object === instanceId && t.property === 'tree:wind.strength');
  assert.deepEqual(track?.keys.map((k) => [k.frame, k.value]), [[0, 0], [20, 20]], 'the wind keys');
  assert.equal(await page.getByTestId('tree-value-wind-strength').textContent(), '20°');
  const roles = (await studio.call((ib) => ib.snapshot().document.models)).map((m) => [m.tree, m.treeRole]);
  assert.deepEqual(roles.sort(), [[false, 'branch'], [true, 'none']].sort(), 'the tree and its branch');
  assert.equal(differingPixels(await studio.pixels(), before), 0, 'the same picture at frame 20');
  assert.deepEqual(studio.errors, []);
});
