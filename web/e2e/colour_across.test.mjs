// Colour across extremes in the page: a curve recoloured in one extreme of the head takes the
// colour in every extreme (the default: it had one colour everywhere), so the in-between shows
// it too; unticked, only the extreme edited changes. One undo takes it all back.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { startStudio } from './support/studio_page.mjs';

let studio, close;
before(async () => { ({ studio, close } = await startStudio()); });
after(() => close());

const curveColours = (id) => studio.call((ib, curveId) => ib.getProject().models[0].extremes
  .map((e) => e.curves.find((c) => c.id === curveId)?.style.color), id);

test('recolouring a curve in one extreme recolours it in every extreme, and undo takes it back', async () => {
  await studio.call((ib) => ib.openExample(2));  // the head
  const { model, curve } = await studio.call((ib) => {
    const m = ib.models()[0].id;
    ib.setCameraView(false);
    ib.selectModel(m);
    ib.editExtreme(ib.modelInfo().extremes[1].id);
    ib.fitToDrawing();  // the head is drawn where the camera frames it, not at the paper's corner
    return { model: m, curve: ib.sortingOrder().curves.filter((c) => c.visible).at(-1).id };
  });
  assert.ok(model && curve);
  // Select it through the page: a tap on the middle of the curve with the select tool.
  await studio.call((ib) => ib.setTool('select'));
  const at = await studio.call((ib, id) => {
    let path = null;
    for (let i = 0; ; i++) { const d = ib.drawingPath(i); if (!d) break; if (d.id === id) path = d; }
    const segments = (path.points.length / 2 - 1) / 3, k = 3 * Math.floor(segments / 2), v = ib.getView();  // an on-curve point
    return { x: path.points[2 * k] * v.zoom + v.panX, y: path.points[2 * k + 1] * v.zoom + v.panY };
  }, curve);
  await studio.stroke([at, at], { pointerType: 'mouse' });
  assert.deepEqual(await studio.call((ib) => ib.selectedIds()), [curve]);
  const before = await curveColours(curve);
  assert.equal(new Set(before.map(String)).size, 1, 'one colour everywhere to start with');
  const box = studio.page.getByTestId('selection-every-extreme');
  assert.equal(await box.isVisible(), true, 'offered in an extreme');
  assert.equal(await box.isChecked(), true, 'on by default: the curve had one colour everywhere');
  await studio.page.getByTestId('selection-color').evaluate((e) => { e.value = '#d02020'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await studio.settle();
  const red = await curveColours(curve);
  for (const c of red) assert.ok(Math.abs(c[0] - 0.816) < 0.01 && c[1] < 0.2, `red in every extreme: ${c}`);
  await studio.page.getByTestId('undo').click();
  await studio.settle();
  assert.deepEqual(await curveColours(curve), before, 'one undo gives every extreme back its colour');

  await studio.page.getByTestId('selection-every-extreme').uncheck();
  await studio.page.getByTestId('selection-color').evaluate((e) => { e.value = '#2040d0'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await studio.settle();
  const mixed = await curveColours(curve);
  assert.deepEqual(mixed.filter((c, i) => i !== 1), before.filter((c, i) => i !== 1), 'the other extremes keep theirs');
  assert.ok(mixed[1][2] > 0.7, 'the edited extreme is blue');
  await studio.settle();
  assert.equal(await box.isChecked(), false, 'now that it differs, the default is off');
  await studio.page.screenshot({ path: `${process.env.SHOTS ?? '/tmp'}/colour-across.png` });
  assert.deepEqual(studio.errors, []);
});
