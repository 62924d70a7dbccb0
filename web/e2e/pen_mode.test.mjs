// Pen mode with real touch and pen input (DevTools protocol): a palm that lands before the pen
// leaves nothing, one finger pans, and switched off a finger draws again, across a reload.
// E2E_SHOTS=dir keeps the screenshots looked at.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { inkCount, line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio({ width: 1100, height: 800 }); studio = run.studio; });
after(async () => { await run?.close(); });

const shot = async (name) => {
  if (process.env.E2E_SHOTS) writeFileSync(join(process.env.E2E_SHOTS, name), await studio.page.screenshot());
};

/// Touch points {id: [x, y]} in canvas CSS px, as one touch event of `type`.
function touch(type, points) {
  const touchPoints = Object.entries(points).map(([id, [x, y]]) => ({ id: +id, x: studio.box.x + x, y: studio.box.y + y }));
  return studio.cdp.send('Input.dispatchTouchEvent', { type, touchPoints });
}

/// One finger from a to b in `n` steps, lifted at the end.
async function fingerDrag(a, b, n = 10, id = 1) {
  await touch('touchStart', { [id]: a });
  for (let i = 1; i <= n; i++) await touch('touchMove', { [id]: [a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n] });
  await touch('touchEnd', {});
  await studio.settle();
}

const penModeShown = () => studio.page.getByTestId('pen-mode').getAttribute('aria-pressed');
const strokes = () => studio.call((ib) => ib.getProject().strokes);

test('a palm resting before the pen is first used draws nothing: the pen switches pen mode on', async () => {
  assert.equal(await studio.call((ib) => ib.penMode()), false, 'a first visit: touch draws');
  assert.equal(await penModeShown(), 'false');
  // The palm lands and slides a little, as a hand settling on the tablet...
  await touch('touchStart', { 1: [600, 380] });
  for (let i = 1; i <= 4; i++) await touch('touchMove', { 1: [600 + 12 * i, 380 + 4 * i] });
  await studio.settle();
  // ... then the pen draws above it while the palm stays down.
  await studio.stroke(line([150, 150], [450, 220], 16, 0.6));
  await touch('touchMove', { 1: [660, 400] });
  await touch('touchEnd', {});
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.penMode()), true);
  assert.equal(await penModeShown(), 'true');
  assert.equal((await strokes()).length, 1, 'only the pen stroke');
  const img = await studio.pixels();
  assert.ok(inkCount(img, 150, 140, 450, 230) > 300, 'the pen stroke is drawn');
  assert.equal(inkCount(img, 580, 360, 700, 420), 0, 'nothing where the palm was');
  assert.match(await studio.call((ib) => ib.message().text), /Pen detected/);
  await shot('pen_mode_palm_then_pen.png');
});

test('in pen mode one finger pans the paper, and two fingers still pan and zoom', async () => {
  const before = await studio.call((ib) => ib.getView());
  await fingerDrag([600, 300], [700, 340], 5);
  const panned = await studio.call((ib) => ib.getView());
  assert.ok(Math.abs(panned.panX - before.panX - 100) < 2 && Math.abs(panned.panY - before.panY - 40) < 2,
    `panned by ${panned.panX - before.panX}, ${panned.panY - before.panY}`);
  assert.equal(panned.zoom, before.zoom);
  await touch('touchStart', { 1: [400, 400] });
  await touch('touchStart', { 1: [400, 400], 2: [500, 400] });
  for (let i = 1; i <= 5; i++) await touch('touchMove', { 1: [400 - 10 * i, 400], 2: [500 + 10 * i, 400] });
  await touch('touchEnd', {});
  await studio.settle();
  const zoomed = await studio.call((ib) => ib.getView());
  assert.ok(Math.abs(zoomed.zoom / panned.zoom - 2) < 0.05, `pinched to ${zoomed.zoom / panned.zoom}x`);
  assert.equal((await strokes()).length, 1, 'no finger drew');
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 1 }));
});

test('switched off a finger draws again; it stays off when the pen comes back and across a reload; on again a finger pans', async () => {
  await studio.page.getByTestId('pen-mode').click();
  assert.equal(await penModeShown(), 'false');
  await fingerDrag([150, 300], [450, 330], 12);
  assert.equal((await strokes()).length, 2, 'the finger drew');
  assert.ok(inkCount(await studio.pixels(), 150, 290, 450, 340) > 200);
  await studio.stroke(line([150, 420], [450, 440], 12, 0.5));
  assert.equal(await studio.call((ib) => ib.penMode()), false, 'a pen seen again leaves it off');
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.equal(await studio.call((ib) => ib.penMode()), false, 'remembered off');
  assert.equal(await penModeShown(), 'false');
  assert.equal((await strokes()).length, 3, 'the drawing restored');
  await studio.page.getByTestId('pen-mode').click();
  assert.equal(await penModeShown(), 'true');
  await fingerDrag([600, 420], [620, 420], 4);
  assert.equal((await strokes()).length, 3, 'switched on again: the finger panned');
  await shot('pen_mode_after_reload.png');
  assert.deepEqual(studio.errors, []);
});
