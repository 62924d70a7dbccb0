// Drawing input from an animator's hands, with real touch, pen, mouse and key events (DevTools
// protocol): pen mode (a palm that lands before the pen leaves nothing, one finger pans, switched
// off a finger draws again, across a reload), then the brush from the keyboard ([ ] change the
// next stroke's width, { } its opacity), the eyedropper taking a stroke's line or fill colour for
// the next stroke, and the recent colours following and surviving a reload. One studio for all
// (its start is most of the time): the pen-mode tests come first, while no pen has been seen.
// E2E_SHOTS=dir keeps the screenshots looked at.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { inkCount, inkHeightAt, line, rgbAt, startStudio } from './support/studio_page.mjs';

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
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 1 }));
});

// ---- The brush from the keyboard, the eyedropper, recent colours ----
const mouseLine = (a, b) => studio.stroke(line(a, b, 30), { pointerType: 'mouse' });
const click = (x, y) => studio.stroke([{ x, y }, { x, y }], { pointerType: 'mouse' });
const brush = () => studio.call((ib) => ib.getBrush());
const message = () => studio.call((ib) => ib.message().text);
const lastPath = () => studio.call((ib) => ib.drawingPath(ib.getProject().strokes.length - 1));

test('[ and ] change the next stroke\'s width, { and } its opacity; the status line and sliders say so', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ color: '#000000', minWidth: 1, maxWidth: 6, opacity: 1 }); });
  await mouseLine([100, 100], [400, 100]);  // a mouse draws at Max width
  for (let i = 0; i < 3; i++) await studio.page.keyboard.press(']');
  assert.equal(await message(), 'Brush size 12 px');
  assert.deepEqual([(await brush()).maxWidth, (await brush()).minWidth], [12, 2]);
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="width-max"]').value === '12', null, { timeout: 5000 });
  assert.equal(await studio.page.locator('[data-for="width-max"]').textContent(), '12 px');
  await mouseLine([100, 200], [400, 200]);
  const img = await studio.pixels();
  const thin = inkHeightAt(img, 250, 80, 120), thick = inkHeightAt(img, 250, 180, 220);
  assert.ok(Math.abs(thin - 6) <= 1.5 && Math.abs(thick - 12) <= 1.5, `widths ${thin} and ${thick} px`);
  assert.equal(Math.max(...(await lastPath()).widths), 12);
  await studio.page.keyboard.press('[');
  assert.equal(await message(), 'Brush size 9.5 px');
  // Opacity: Shift+[ twice, with the keys' codes as a keyboard sends them.
  await studio.page.keyboard.press('Shift+BracketLeft');
  await studio.page.keyboard.press('Shift+BracketLeft');
  assert.equal(await message(), 'Brush opacity 80%');
  assert.equal((await brush()).opacity, 0.8);
  // The panel shows it on its next refresh (an animation frame, late on a loaded machine).
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="brush-opacity"]').value === '0.8', null, { timeout: 5000 });
  await mouseLine([100, 300], [400, 300]);
  assert.ok(Math.abs((await lastPath()).opacity - 0.8) < 1e-6);
  // Blended in linear light: 20% of white's light, shown in sRGB.
  const grey = rgbAt(await studio.pixels(), 250, 300)[0];
  const expected = 255 * (1.055 * 0.2 ** (1 / 2.4) - 0.055);
  assert.ok(Math.abs(grey - expected) < 8, `80% black over white reads ${grey}, not ${expected.toFixed(0)}`);
  await studio.page.keyboard.press('Shift+BracketRight');
  assert.equal(await message(), 'Brush opacity 90%');
  await shot('brush_keys_widths.png');
});

test('the eyedropper takes a stroke\'s line or fill colour for the next stroke; empty paper changes nothing', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ color: '#d02030', maxWidth: 8, opacity: 1, fillClosed: false }); });
  await studio.stroke(line([100, 150], [500, 150], 40, 0.8));
  // A closed shape filled green with a dark line.
  await studio.call((ib) => ib.setBrush({ color: '#202020', fillClosed: true, fillColor: '#30a050' }));
  const ring = Array.from({ length: 49 }, (_, i) => ({ x: 600 + 80 * Math.cos(i * Math.PI / 24), y: 300 + 80 * Math.sin(i * Math.PI / 24), pressure: 0.6 }));
  await studio.stroke(ring);
  await studio.call((ib) => ib.setBrush({ color: '#1040e0', fillClosed: false }));
  assert.equal(await studio.call((ib) => ib.getProject().strokes.length), 2);

  await studio.page.keyboard.press('i');
  assert.equal(await studio.call((ib) => ib.eyedropperArmed()), true);
  assert.match(await studio.page.locator('#paper').getAttribute('class'), /eyedropper/);
  assert.match(await studio.page.evaluate(() => getComputedStyle(window.inkbetween.canvas).cursor), /^url\(/, 'the pipette cursor');
  assert.equal(await studio.page.getByTestId('eyedropper').getAttribute('aria-pressed'), 'true');
  await click(300, 400);  // empty paper
  assert.match(await message(), /No stroke there/);
  assert.equal((await brush()).color, '#1040e0');
  assert.equal(await studio.call((ib) => ib.eyedropperArmed()), true, 'still armed after a miss');
  await click(300, 151);  // on the red line
  assert.equal((await brush()).color, '#d02030');
  assert.match(await message(), /Took the line colour #d02030/);
  assert.equal(await studio.call((ib) => ib.eyedropperArmed()), false);
  assert.equal(await studio.call((ib) => ib.getTool()), 'pen', 'the tool in hand is back');
  assert.equal(await studio.call((ib) => ib.getProject().strokes.length), 2, 'the pick drew nothing');
  await studio.stroke(line([100, 450], [500, 450], 40, 0.8));
  assert.deepEqual(rgbAt(await studio.pixels(), 300, 450).map((v) => Math.round(v / 8)), [0xd0, 0x20, 0x30].map((v) => Math.round(v / 8)));

  // The button arms it too; inside the filled shape it takes the fill.
  await studio.page.getByTestId('eyedropper').click();
  await click(610, 290);
  assert.equal((await brush()).color, '#30a050');
  assert.match(await message(), /fill colour/);
  // Escape puts it down without taking anything.
  await studio.page.keyboard.press('I');
  await studio.page.keyboard.press('Escape');
  assert.equal(await studio.call((ib) => ib.eyedropperArmed()), false);
  await click(250, 470);
  assert.equal(await studio.call((ib) => ib.getProject().strokes.length), 4, 'after Escape a click draws again');
  assert.equal((await brush()).color, '#30a050');
  const reading = await studio.call((ib) => ib.strokeColourAt(610, 290));
  const ringId = await studio.call((ib) => ib.getProject().strokes[1].id);
  assert.deepEqual({ ...reading, r: 0, g: 0, b: 0 }, { hex: '#30a050', r: 0, g: 0, b: 0, a: 1, fill: true, strokeId: ringId });
  assert.ok([reading.r, reading.g, reading.b].every((v, i) => Math.abs(v - [0x30, 0xa0, 0x50][i] / 255) < 1e-6));
  assert.equal(await studio.call((ib) => ib.strokeColourAt(300, 480)), null, 'empty paper');
  assert.equal(await studio.call((ib) => ib.strokeColourAt(NaN, 10)), null);
  assert.deepEqual(await studio.call((ib) => ib.message()), { text: 'A point on the canvas needs finite numbers', kind: 'error' });
  await shot('eyedropper.png');
});

test('recent colours: the colours drawn with and picked, newest first; a click uses one; they survive a reload', async () => {
  const row = async () => studio.page.locator('[data-testid="recent-colours"] [data-colour]').evaluateAll((bs) => bs.map((b) => b.dataset.colour));
  const recent = await studio.call((ib) => ib.recentColours());
  assert.deepEqual(recent.slice(0, 4), ['#30a050', '#d02030', '#202020', '#000000']);
  assert.deepEqual(await row(), recent);
  assert.ok(!recent.includes('#1040e0'), 'a colour set but never drawn with is not recent');
  await studio.page.getByTestId('recent-colour-1').click();
  assert.equal((await brush()).color, '#d02030');
  assert.equal(await studio.page.getByTestId('recent-colour-1').getAttribute('aria-pressed'), 'true');
  await studio.reload();
  assert.deepEqual(await studio.call((ib) => ib.recentColours()), recent);
  assert.deepEqual(await row(), recent);
  await shot('recent_colours_after_reload.png');
  assert.deepEqual(studio.errors, []);
});

test('? opens the sheet of every shortcut, keys wait while it is open, Escape puts it away', async () => {
  const sheet = studio.page.getByTestId('shortcuts-sheet');
  await studio.page.locator('body').click({ position: { x: 5, y: 790 } });  // focus off any button
  await studio.page.keyboard.press('?');
  assert.equal(await sheet.evaluate((d) => d.open), true);
  const rows = await sheet.locator('tr').count();
  const listed = await studio.page.evaluate(async () => (await import('/web/src/shortcuts.js')).SHORTCUTS.filter((s) => s.keys).length);
  assert.equal(rows, listed, 'one row per entry of the table');
  assert.match(await sheet.textContent(), /eyedropper.*close the selected strokes/s);
  const tool = await studio.call((ib) => ib.getTool());
  await studio.page.keyboard.press('e');
  assert.equal(await studio.call((ib) => ib.getTool()), tool, 'a tool key waits while the sheet is open');
  await shot('shortcuts_sheet.png');
  await studio.page.keyboard.press('Escape');
  assert.equal(await sheet.evaluate((d) => d.open), false);
  await studio.page.getByTestId('shortcuts-button').click();
  assert.equal(await sheet.evaluate((d) => d.open), true, 'the top bar button opens it too');
  await studio.page.getByTestId('shortcuts-close').click();
  assert.equal(await sheet.evaluate((d) => d.open), false);
  assert.deepEqual(studio.errors, []);
});
