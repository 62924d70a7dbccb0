// The 2.5D workflow in the real browser, through the panels: draw two extremes of a model with
// the pen, see the in-between at the slider, key the instance's yaw on the timeline, play it,
// reload it from the autosave, and reorder curves in the Sorting order panel by drag and drop.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, inkCount, line, rgbAt, samePixels, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const byTestId = (id) => page.locator(`[data-testid="${id}"]`);
/// Moves a range slider as a hand would (an input event per change).
const slide = (id, value) => byTestId(id).evaluate((el, v) => {
  el.value = String(v);
  el.dispatchEvent(new Event('input', { bubbles: true }));
}, value);
const typeValue = async (id, value) => { await byTestId(id).fill(String(value)); await byTestId(id).press('Enter'); };
const rows = (img, y0, y1) => inkCount(img, 140, y0, 460, y1);
// Camera view frames the camera's output on the canvas; these tests compare its picture with the
// extremes as drawn, so they show it unscaled from the canvas's corner, as the paper was.
const inner = (img, m = 4) => {
  const w = img.width - 2 * m, h = img.height - 2 * m, data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; ++y) data.set(img.data.subarray(4 * ((y + m) * img.width + m), 4 * ((y + m) * img.width + m + w)), 4 * y * w);
  return { width: w, height: h, data };
};
const unscaled = () => studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 1 }));

let modelId, sideImage;

test('two extremes drawn with the pen; the slider between them shows the in-between', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 5, maxWidth: 5, color: '#1c1c22' }); });
  await studio.openSection('models');  // the pen's panel opens the brush; Models is a heading
  await byTestId('model-new').click();
  modelId = await studio.call((ib) => ib.selectedModel());
  assert.ok(modelId, 'a model is selected');
  assert.match(await studio.textMatching('pose-state', /editing extreme 1/), /editing extreme 1/);
  await studio.stroke(line([150, 150], [450, 150], 60, 0.7));
  let img = await studio.pixels();
  assert.ok(rows(img, 140, 160) > 500, 'the front extreme is drawn');

  await slide('channel-slider-yaw', 90);
  await studio.settle();
  assert.match(await studio.textMatching('pose-state', /in-between/), /in-between/);
  // Drawing on the in-between makes an extreme there (one undo takes both back) ...
  await studio.stroke(line([150, 400], [450, 400], 20, 0.7));
  assert.match(await studio.textMatching('pose-state', /editing extreme 2/), /editing extreme 2/);
  assert.match(await studio.textMatching('paper-note', /New extreme/), /New extreme 2 at Y 90°, X 0°/);
  await studio.call((ib) => ib.undo());
  assert.match(await studio.textMatching('pose-state', /in-between/), /in-between/);
  // ... as Create extreme here does without an edit.
  await byTestId('extreme-create').click();
  assert.match(await studio.textMatching('pose-state', /editing extreme 2/), /editing extreme 2/);

  // Copy and re-edit: drag the copied stroke 160 px down with the select tool and the pen.
  await byTestId('tool-select').click();
  await studio.stroke(line([200, 150], [200, 310], 40));
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1, 'the dragged stroke is selected');
  await studio.call((ib) => ib.clearSelection());
  sideImage = await studio.pixels();
  assert.ok(rows(sideImage, 300, 320) > 500 && rows(sideImage, 140, 160) === 0, 'the side extreme is moved');
  const info = await studio.call((ib) => ib.modelInfo());
  assert.deepEqual(info.extremes.map((e) => e.coords), [[0, 0], [90, 0]]);

  await slide('channel-slider-yaw', 45);
  img = await studio.pixels();
  assert.ok(rows(img, 220, 240) > 500, 'the in-between lies halfway, at y = 230');
  assert.equal(rows(img, 140, 160), 0, 'not on the front extreme');
  assert.equal(rows(img, 300, 320), 0, 'not on the side extreme');
  assert.deepEqual(studio.errors, []);
});

test('keys on the yaw at frames 0 and 23 play from the front to the side extreme', async () => {
  await byTestId('scene-add-instance').click();
  const inst = await studio.call((ib) => ib.scene().instances[0].id);
  await typeValue('tl-frame-count', 24);
  await typeValue('tl-frame', 0);
  await typeValue(`prop-${inst}-yaw`, 0);
  await byTestId(`setkey-${inst}-yaw`).click();
  await typeValue('tl-frame', 23);
  await typeValue(`prop-${inst}-yaw`, 90);
  await byTestId(`setkey-${inst}-yaw`).click();
  await studio.settle();
  assert.equal(await byTestId(`key-${inst}-yaw-0`).count(), 1, 'a diamond at frame 0');
  assert.equal(await byTestId(`key-${inst}-yaw-23`).count(), 1, 'a diamond at frame 23');

  await typeValue('tl-frame', 0);
  if ((await byTestId('tl-loop').getAttribute('aria-pressed')) === 'true') await byTestId('tl-loop').click();
  await studio.call((ib) => ib.setOutput({ safeArea: false }));
  await byTestId('tl-fps').selectOption('12');  // the 24 frames take 2 s
  await byTestId('tl-play').click();
  await unscaled();
  // Held half-way in the page itself (a screenshot can take longer than the whole 2 s on a
  // loaded machine), shot there, then played on to the end: the picture moved in between.
  await page.waitForFunction(() => window.inkbetween.frame() >= 6 && window.inkbetween.pause() >= 0, null, { timeout: 5000 });
  const mid = { frame: await studio.call((ib) => ib.frame()), img: await studio.pixels() };
  assert.ok(mid.frame > 0 && mid.frame < 23, `held between the keys, at frame ${mid.frame}`);
  await byTestId('tl-play').click();
  await page.waitForFunction(() => !window.inkbetween.playing(), null, { timeout: 5000 });
  assert.equal(await studio.call((ib) => ib.frame()), 23, 'stops on the last frame');
  const end = await studio.pixels();
  const tl = await studio.call((ib) => [ib.timeline(), ib.stats(), ib.cameraView()]);
  assert.ok(!samePixels(mid.img, end), `frame ${mid.frame} and the last differ (ink ${rows(mid.img, 0, 630)}, ${rows(end, 0, 630)}) ${JSON.stringify(tl)}`);
  // The field's 1.5 px frame runs along the canvas's top and left edges: compare inside them.
  const diff = differingPixels(inner(end), inner(sideImage));
  assert.ok(diff < 40, `the last frame is the side extreme (${diff} pixels differ)`);
  assert.ok(rows(end, 300, 320) > 500);
});

test('values typed field after field (Tab between them) are all kept, though each key redraws the rows', async () => {
  const inst = await studio.call((ib) => ib.scene().instances[0].id);
  await typeValue('tl-frame', 12);
  await byTestId(`prop-${inst}-yaw`).selectText();
  // As a hand types: a key at frame 12 from the yaw, then straight on to the pitch and the roll.
  await page.keyboard.type('40');
  await page.keyboard.press('Tab');  // to the yaw's key button
  await page.keyboard.press('Tab');  // the pitch's field
  await page.keyboard.type('10');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  await page.keyboard.type('5');
  await page.keyboard.press('Enter');
  await studio.settle();
  const yawAt12 = await studio.call((ib, id) => ib.timeline().tracks
    .find((t) => t.object === id && t.property === 'yaw').keys.find((k) => k.frame === 12)?.value, inst);
  assert.equal(yawAt12, 40, 'the yaw keyed');
  const [, pitch, roll] = await studio.call((ib) => ib.scene().instances[0].orientation);
  assert.equal(pitch, 10, 'the pitch typed after the yaw\'s key redrew the rows');
  assert.equal(roll, 5, 'the roll');
  // Taken back, so the tests after this one see the two yaw keys alone.
  for (let i = 0; i < 3; i++) await studio.call((ib) => ib.undo());
  await studio.settle();
  assert.equal(await byTestId(`key-${inst}-yaw-12`).count(), 0);
});

test('after a reload from the autosave the animation is the same', async () => {
  await studio.call((ib) => ib.goToFrame(12));
  await unscaled();
  const before = await studio.pixels();
  assert.ok(rows(before, 140, 330) > 500, 'frame 12 shows the drawing');
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.equal(await studio.call((ib) => ib.models().length), 1);
  await typeValue('tl-frame', 12);
  await unscaled();
  const after = await studio.pixels();
  assert.ok(samePixels(before, after), `frame 12 after reload (${differingPixels(before, after)} pixels differ)`);
});

test('the sorting order panel reorders curves by drag and drop, and the picture follows', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.openSection('models');
  await byTestId('model-new').click();
  await studio.call((ib) => ib.setBrush({ minWidth: 16, maxWidth: 16, color: '#d02020' }));
  await studio.stroke(line([150, 250], [450, 250], 40, 0.7));
  await studio.call((ib) => ib.setBrush({ color: '#2040d0' }));
  await studio.stroke(line([300, 120], [300, 380], 40, 0.7));
  await studio.call((ib) => ib.clearSelection());
  let img = await studio.pixels();
  const blue = rgbAt(img, 300, 250);
  assert.ok(blue[2] > 150 && blue[0] < 100, `the later (blue) stroke is in front: ${blue}`);

  const order = await studio.call((ib) => ib.sortingOrder().curves.map((c) => c.id));
  assert.equal(order.length, 2);
  const red = byTestId(`sort-curve-${order[0]}`);
  await studio.openSection('sorting');
  await byTestId('sorting-section').scrollIntoViewIfNeeded();  // as a hand scrolls the panel to it
  const other = await byTestId(`sort-curve-${order[1]}`).boundingBox();
  const box = await red.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 + (other.y + other.height - box.y) * (i / 8));
  await page.mouse.up();
  await studio.settle();
  assert.deepEqual(await studio.call((ib) => ib.sortingOrder().curves.map((c) => c.id)), [order[1], order[0]]);
  img = await studio.pixels();
  const now = rgbAt(img, 300, 250);
  assert.ok(now[0] > 150 && now[2] < 100, `the red stroke is in front now: ${now}`);

  await byTestId(`eye-${order[0]}`).click();
  img = await studio.pixels();
  assert.ok(rgbAt(img, 200, 250)[0] > 200 && rgbAt(img, 200, 250)[1] > 200, 'hidden: only a faint trace of red is left');
  await studio.call((ib) => ib.undo());
  assert.deepEqual(studio.errors, []);
});
