// The Pose section's sliders dragged with a pen as an animator would: end to end through the
// extremes' snaps, finer with Shift, typed as numbers; the paper says when it shows an in-between.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';

import { startStudio } from './support/studio_page.mjs';

let studio, close;
before(async () => {
  ({ studio, close } = await startStudio());
  await studio.call((ib) => ib.openExample(2));  // the head: extremes at Y 0, 45 and 90
  await studio.call((ib) => { ib.setCameraView(false); ib.selectModel(ib.models()[0].id); });
  await studio.settle();
});
after(() => close());

const yaw = () => studio.call((ib) => ib.snapshot().selection.sliders.coords[0]);
const SHIFT = 8;  // CDP modifier bit

async function penDrag(testId, fromPx, toPx, { modifiers = 0, steps = 40 } = {}) {
  const box = await studio.page.getByTestId(testId).boundingBox();
  const y = box.y + box.height / 2, x0 = box.x + 8 + fromPx;
  const send = (type, x, buttons) => studio.cdp.send('Input.dispatchMouseEvent', {
    type, x, y, button: 'left', buttons, clickCount: 1, pointerType: 'pen', force: 0.5, modifiers });
  await send('mousePressed', x0, 1);
  for (let i = 1; i <= steps; i++) {
    await send('mouseMoved', x0 + (toPx - fromPx) * i / steps, 1);
    if (i % 4 === 0) await studio.settle();  // the panel redraws under the pen as it goes
  }
  await send('mouseReleased', box.x + 8 + toPx, 0);
  await studio.settle();
  return box;
}

test('a pen drag on the Y rotation slider runs past the extremes to where the pen stops', async () => {
  const box = await penDrag('channel-slider-yaw', 0, 150);
  const expected = 150 / (box.width - 16) * 360;
  assert.ok(Math.abs(await yaw() - expected) < 3, `yaw ${await yaw()} near ${expected}`);
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), true, 'the paper says it shows an in-between');
  assert.equal(await studio.page.getByTestId('paper').evaluate((e) => e.classList.contains('inbetween')), true);
});

test('with Shift the slider moves ten times finer, and snaps onto no extreme', async () => {
  const box = await penDrag('channel-slider-yaw', 0, 40);
  const coarse = await yaw();
  assert.ok(Math.abs(coarse - 40 / (box.width - 16) * 360) < 3, `coarse ${coarse}`);
  await penDrag('channel-slider-yaw', 40, 60, { modifiers: SHIFT });
  const fine = await yaw();
  // The fine drag starts where the pen went down (40 px); 20 px fine are 2 px coarse.
  const want = coarse + 20 / (box.width - 16) * 36;
  assert.ok(Math.abs(fine - want) < 0.6, `fine ${fine}, want ${want}`);
});

test('a typed value sets the channel; an empty box is refused and shows the value again', async () => {
  const box = studio.page.getByTestId('channel-value-yaw');
  await box.fill('45');
  await box.press('Enter');
  await studio.settle();
  assert.equal(await yaw(), 45);
  assert.match(await studio.textMatching('pose-state', /editing extreme 2/), /editing extreme 2/, 'typed onto an extreme edits it');
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), false, 'no badge on an extreme');
  await box.fill('33.5');
  await box.press('Enter');
  await studio.settle();
  assert.equal(await yaw(), 33.5);
  await box.fill('');
  await box.press('Enter');
  await studio.settle();
  assert.equal(await yaw(), 33.5, 'nothing changed');
  assert.match((await studio.call((ib) => ib.message())).text, /type a number from 0 to 360/);
  assert.equal(await box.inputValue(), '33.5');
  assert.deepEqual(studio.errors, []);
});

test('the sorting order names each curve by its part and place, with its colour', async () => {
  await studio.call((ib) => ib.editExtreme(ib.modelInfo().extremes[0].id));
  await studio.settle();
  const rows = studio.page.locator('[data-testid="sorting-order"] .sort-curve');
  const names = await rows.locator('.name').allTextContents();
  assert.ok(names.length >= 5, `${names.length} curves listed`);
  const parts = (await studio.call((ib) => ib.modelInfo().parts)).map((p) => p.name);
  for (const n of names) assert.match(n, new RegExp(`^(${parts.join('|')}|curve) \\d+$`), n);
  assert.equal(new Set(names).size, names.length, 'no two curves share a name');
  const swatch = await rows.first().locator('.swatch').evaluate((e) => getComputedStyle(e).backgroundColor);
  assert.match(swatch, /^rgb\(/);
  await studio.page.getByTestId('sorting-section').screenshot({ path: `${process.env.SHOTS ?? '/tmp'}/sorting-names.png` });
});
