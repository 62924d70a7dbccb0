// Real pen drags with the select tool, and the model's blend mode in the Model panel.
// - Dragging an unselected stroke selects and moves it by the dragged distance; dragging a
//   selected one (away from its pivot, which a press on would move instead) moves it again;
//   undo puts it back step by step.
// - Switching In-betweens to Smooth changes the head's in-between between its three yaw
//   extremes, is saved, survives a reload, and undoes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const byTestId = (id) => page.locator(`[data-testid="${id}"]`);
const points = (i = 0) => studio.call((ib, k) => ib.strokePath(k).points, i);

function assertMovedBy(now, was, dx, dy, what) {
  assert.equal(now.length, was.length, `${what}: same control points`);
  for (let k = 0; k < now.length; k += 2) {
    assert.ok(Math.abs(now[k] - was[k] - dx) < 1e-6 && Math.abs(now[k + 1] - was[k + 1] - dy) < 1e-6,
      `${what}: point ${k / 2} moved by (${now[k] - was[k]}, ${now[k + 1] - was[k + 1]}), not (${dx}, ${dy})`);
  }
}

test('pen drags with the select tool move strokes by the dragged distance; undo puts them back', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setView({ panX: 0, panY: 0, zoom: 1 }); });
  await studio.stroke(line([150, 200], [450, 200], 40, 0.6));
  const drawn = await points();
  await byTestId('tool-select').click();
  assert.equal(await studio.call((ib) => ib.selectionCount()), 0);

  await studio.stroke(line([250, 201], [290, 261], 30, 0.6));  // on the unselected stroke
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1, 'the dragged stroke is selected');
  const moved = await points();
  assertMovedBy(moved, drawn, 40, 60, 'unselected drag');

  await studio.stroke(line([200, 261], [230, 311], 30, 0.6));  // on the selected stroke, off its pivot at (340, 260)
  assertMovedBy(await points(), moved, 30, 50, 'selected drag');

  assert.equal(await studio.call((ib) => ib.undo()), true);
  assertMovedBy(await points(), moved, 0, 0, 'first undo');
  assert.equal(await studio.call((ib) => ib.undo()), true);
  assertMovedBy(await points(), drawn, 0, 0, 'second undo');
  assert.deepEqual(studio.errors, []);
});

test('In-betweens: Smooth changes the head turning between its extremes, is saved and undoes', async () => {
  page.once('dialog', (d) => d.accept());  // the earlier tests' drawing is replaced: the studio asks
  await byTestId('file-menu-button').click();
  await byTestId('file-example-2').click();
  // The example is fetched before it opens: wait for it rather than for a frame or two.
  await page.waitForFunction(() => window.inkbetween.projectName() === 'head', null, { timeout: 15_000 });
  await studio.settle();
  const modelId = await studio.call((ib) => ib.models()[0].id);
  await studio.openSection('models');
  await byTestId(`model-${modelId}`).click();
  // The head turns both ways: front, three-quarter and profile on either side.
  assert.deepEqual(await studio.call((ib) => ib.modelInfo().extremes.map((e) => e.coords[0])), [0, 45, 90, 270, 315]);
  assert.equal(await byTestId('model-blend').inputValue(), 'linear');
  const shownAt = (yaw) => studio.call((ib, y) => {
    ib.setChannel('yaw', y);
    const out = [];
    for (let i = 0, p; (p = ib.drawingPath(i)); i++) out.push(...p.points);
    return out;
  }, yaw);
  const linear = await shownAt(60);

  await byTestId('model-blend').selectOption('smooth');
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.modelInfo().blend), 'smooth');
  assert.equal((await studio.call((ib) => ib.getProject())).models[0].blend, 'smooth', 'saved in the file');
  const smooth = await shownAt(60);
  assert.equal(smooth.length, linear.length);
  const change = Math.max(...smooth.map((v, i) => Math.abs(v - linear[i])));
  assert.ok(change > 0.5, `the in-between at yaw 60 moves (${change} px at most)`);

  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.openSection('models');
  await byTestId(`model-${modelId}`).click();
  await studio.settle();
  assert.equal(await byTestId('model-blend').inputValue(), 'smooth', 'after a reload');
  const reloaded = await shownAt(60);
  assert.ok(Math.max(...reloaded.map((v, i) => Math.abs(v - smooth[i]))) < 1e-3);

  await byTestId('model-blend').selectOption('linear');
  await studio.settle();
  await studio.call((ib) => ib.undo());
  await studio.settle();
  assert.equal(await byTestId('model-blend').inputValue(), 'smooth', 'undo brings Smooth back');
  assert.deepEqual(studio.errors, []);
});
