// Approximate 3D models in the browser, as an animator works with them (docs/approximate-3d.md
// "In the studio", docs/ui.md "3D"): New object in the 3D section and a circle drawn with the
// pen becomes an object whose silhouette shows as a light blue guide; the model turned by
// numbers; the silhouette copied into a curve; a new extreme from the pose at another yaw,
// turned there; paint laid with the pen on the object and seen in the other extreme; saved and
// reloaded (the autosave), the same picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, inkCount, line, startStudio } from './support/studio_page.mjs';
import { shot } from './support/layout_checks.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const click = async (testId) => { await page.getByTestId(testId).click(); await studio.settle(); };
const info = () => studio.call((ib) => ib.approxInfo());
const type = async (testId, text) => {
  await page.getByTestId(testId).fill(String(text));
  await page.getByTestId(testId).press('Enter');
  await studio.settle();
};
const ring = (cx, cy, r, n = 48) => Array.from({ length: n + 1 }, (_, i) => {
  const t = (2 * Math.PI * i) / n;
  return { x: cx + r * Math.cos(t), y: cy + r * Math.sin(t), pressure: 0.5 };
});
/// Pixels in a box that are the guides' light blue (blue well above red), or the paint's red.
function countWhere(img, [x0, y0, x1, y1], test) {
  let n = 0;
  for (let y = Math.max(0, y0 | 0); y < Math.min(img.height, y1); y++)
    for (let x = Math.max(0, x0 | 0); x < Math.min(img.width, x1); x++) {
      const o = (y * img.width + x) * 4;
      if (test(img.data[o], img.data[o + 1], img.data[o + 2])) n++;
    }
  return n;
}
const blue = (r, g, b) => b > 150 && b - r > 50;
const red = (r, g, b) => r > 120 && r - b > 60 && r - g > 40;

let centre, modelId, firstExtreme, secondExtreme;
const around = (r) => [centre.x - r, centre.y - r, centre.x + r, centre.y + r];

test('New object: a pen circle becomes an object shown by its silhouette, not a curve', async () => {
  await studio.openSection('models');
  await click('model-new');
  modelId = await studio.call((ib) => ib.selectedModel());
  await click('tool-pen');
  await studio.openSection('approx');
  await click('approx-new');
  const box = await page.evaluate(() => window.inkbetween.canvas.getBoundingClientRect().toJSON());
  centre = { x: box.width / 2, y: box.height / 2 };
  await studio.stroke(ring(centre.x, centre.y, 90));
  const i = await info();
  assert.equal(i.objects.length, 1, 'one object');
  assert.equal(i.objects[0].name, 'Object 1');
  assert.equal(await studio.call((ib, id) => ib.modelInfo(id).extremes[0].curves, modelId), 0, 'no curve drawn');
  firstExtreme = i.extreme;
  const img = await studio.pixels();
  assert.ok(countWhere(img, around(110), blue) > 150, 'the silhouette guide shows');
  assert.equal(countWhere(img, around(60), blue), 0, 'only the outline: no shading inside');
  await shot(studio, 'approx-1-object');
});

test('turned by numbers, inked by Copy silhouettes', async () => {
  await click('approx-whole');
  await type('approx-sx', 1.5);
  const i = await info();
  assert.equal(i.modelTransform[6], 1.5, 'the whole model scaled across');
  const img = await studio.pixels();
  assert.ok(countWhere(img, [centre.x + 115, centre.y - 20, centre.x + 150, centre.y + 20], blue) > 5, 'the guide widened');
  await click('approx-copy-silhouettes');
  assert.equal((await info()).silhouetteCurves, 1);
  const inked = await studio.pixels();
  assert.ok(inkCount(inked, centre.x + 110, centre.y - 20, centre.x + 150, centre.y + 20, 120) > 5, 'the copied curve is drawn');
});

test('a new extreme from the pose at another yaw, turned there', async () => {
  await studio.call((ib) => ib.setChannel('yaw', 60));
  await click('approx-new-extreme');
  secondExtreme = (await info()).extreme;
  assert.ok(secondExtreme && secondExtreme !== firstExtreme, 'the new extreme is edited');
  assert.equal((await info()).modelTransform[6], 1.5, 'its pose copied');
  await type('approx-yaw', 50);
  assert.equal((await info()).modelTransform[3], 50);
});

test('painted with the pen on the object, the paint shows in the other extreme', async () => {
  await studio.call((ib) => ib.setBrush({ color: '#c83018', minWidth: 6, maxWidth: 8 }));
  await click('approx-paint');
  await studio.stroke(line([centre.x - 30, centre.y - 10], [centre.x + 30, centre.y + 10], 30));
  const i = await info();
  assert.equal(i.paint.length, 1);
  assert.ok(i.paint[0].particles > 3, `${i.paint[0].particles} particles`);
  assert.ok(countWhere(await studio.pixels(), around(60), red) > 30, 'the paint shows where it was laid');
  await studio.call((ib, id) => ib.editExtreme(id), firstExtreme);
  assert.ok(countWhere(await studio.pixels(), around(80), red) > 30, 'and in the first extreme, on the object there');
  await shot(studio, 'approx-2-painted');
});

test('reloaded (the autosave): the objects, paint and picture are kept', async () => {
  const before = await studio.pixels();
  const saved = await info();
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.call((ib, id) => ib.editExtreme(id), firstExtreme);
  const after = await info();
  assert.equal(after.objects.length, saved.objects.length);
  assert.deepEqual(after.paint, saved.paint);
  assert.equal(differingPixels(await studio.pixels(), before), 0, 'the same picture');
  assert.deepEqual(studio.errors, []);
});
