// Oversketch and closing in the real page with pen events (docs/ui.md, "Oversketch and
// closing"): a pupil in an eye, hatching, colour passes, a correction highlighted while it is
// drawn, Alt, the Oversketch toggle (remembered), a C left open against a loop, and L.
// Strokes are drawn a few samples per animation frame, as a digitiser sends them.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { line, rgbAt, startStudio } from './support/studio_page.mjs';

const SHOTS = process.env.OVERSKETCH_SHOTS;  // a folder to keep the screenshots in, if set
let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const ALT = 1;  // CDP modifier bit

/// Sends `points` as a pen stroke, 6 samples an animation frame; `during` runs before pen-up.
async function drawSlowly(points, { modifiers = 0, during } = {}) {
  const send = (type, p, buttons) => studio.cdp.send('Input.dispatchMouseEvent', {
    type, x: studio.box.x + p.x, y: studio.box.y + p.y, button: 'left', buttons, clickCount: 1,
    pointerType: 'pen', force: p.pressure ?? 0.5, modifiers,
  });
  await send('mousePressed', points[0], 1);
  for (let i = 1; i < points.length; i += 6) {
    await Promise.all(points.slice(i, i + 6).map((p) => send('mouseMoved', p, 1)));
    await studio.settle();
  }
  const seen = during ? await during() : undefined;
  await send('mouseReleased', points.at(-1), 0);
  await studio.settle();
  return seen;
}

const ring = (cx, cy, r, fromDeg = 0, toDeg = 360, step = 4) => {
  const n = Math.max(8, Math.round((Math.abs(toDeg - fromDeg) * Math.PI / 180) * r / step));
  return Array.from({ length: n + 1 }, (_, i) => {
    const t = (fromDeg + (toDeg - fromDeg) * i / n) * Math.PI / 180;
    return { x: cx + r * Math.cos(t), y: cy + r * Math.sin(t), pressure: 0.5 };
  });
};

const strokes = () => studio.call((ib) => ib.getProject().strokes);

async function shot(name) {
  const img = await studio.pixels();
  if (SHOTS) {
    mkdirSync(SHOTS, { recursive: true });
    writeFileSync(join(SHOTS, `${name}.png`), await studio.page.screenshot({ clip: studio.box }));
  }
  return img;
}

/// Pixels of the highlight's orange (over paper or over ink) in a rectangle.
function orange(img, x0, y0, x1, y1) {
  let n = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const [r, g, b] = rgbAt(img, x, y);
    if (r > 170 && r - b > 60 && g < r - 25) n++;
  }
  return n;
}

async function fresh(brush = {}) {
  await studio.call((ib, b) => {
    ib.newProject(); ib.setTool('pen'); ib.setView({ panX: 0, panY: 0, zoom: 1 });
    ib.setBrush({ color: '#1c1c22', minWidth: 0.5, maxWidth: 6, pressure: true, fillClosed: false, oversketch: true, kind: 'solid', opacity: 1, ...b });
  }, brush);
}

test('a pupil drawn in an eye stays its own stroke; the eye stays closed', async () => {
  await fresh();
  await drawSlowly(ring(200, 200, 16, 0, 362));
  await drawSlowly(ring(204, 200, 6, 0, 365));  // starting 6 px from where the eye was begun
  await drawSlowly(ring(330, 200, 24, 0, 362));  // a second eye, its lower lid redrawn
  await drawSlowly(ring(330, 201.5, 24, 30, 150));
  await shot('eye-pupil');
  const s = await strokes();
  assert.equal(s.length, 3, 'eye, pupil, second eye (corrected)');
  assert.ok(s[0].closed && s[2].closed, 'both eyes closed');
});

test('hatching 4 px apart at zoom 1 and 6 screen px apart at zoom 2 keeps every line', async () => {
  await fresh();
  for (let i = 0; i < 5; i++) await drawSlowly(line([100 + 4 * i, 300], [180 + 4 * i, 420], 24));
  await studio.call((ib) => ib.setView({ panX: -200, panY: -300, zoom: 2 }));
  for (let i = 0; i < 5; i++) await drawSlowly(line([360 + 6 * i, 300], [460 + 6 * i, 460], 30));
  await shot('hatching');
  assert.equal((await strokes()).length, 10);
});

test('a blue pass over a red line never merges with it', async () => {
  await fresh({ color: '#d02020' });
  await drawSlowly(line([100, 500], [500, 500], 60));
  const red = (await strokes())[0];
  await studio.call((ib) => ib.setBrush({ color: '#2040e0' }));
  await drawSlowly(line([180, 502], [420, 502], 40));   // right over it
  await drawSlowly(line([180, 514], [420, 514], 40));   // 14 px beside it
  await drawSlowly(line([500, 500], [600, 520], 30));   // on from its end
  await shot('colour-passes');
  const s = await strokes();
  assert.equal(s.length, 4);
  assert.deepEqual(s[0], red, 'the red line is untouched');
});

test('a correction is highlighted in orange while drawn, and pen-up replaces that part', async () => {
  await fresh();
  await drawSlowly(line([100, 300], [600, 300], 70));
  const id = (await strokes())[0].id;
  const mid = await drawSlowly(line([250, 302], [450, 302], 36), {
    during: async () => ({ preview: await studio.call((ib) => ib.oversketchPreview()), img: await shot('correction-highlight') }),
  });
  assert.deepEqual(mid.preview, { strokeId: id, kind: 'replace' });
  assert.ok(orange(mid.img, 260, 285, 440, 320) > 400, 'the part to be replaced is orange');
  assert.equal(orange(mid.img, 100, 285, 230, 320), 0, 'the rest of the line is not');
  const after = await shot('correction-done');
  assert.equal(orange(after, 0, 0, after.width, after.height), 0, 'the highlight goes with the pen');
  const s = await strokes();
  assert.equal(s.length, 1);
  assert.equal(s[0].id, id);
  // Starting at its end and going on extends it, highlighted likewise.
  const ext = await drawSlowly(line([600, 300], [700, 330], 30), { during: () => studio.call((ib) => ib.oversketchPreview()) });
  assert.deepEqual(ext, { strokeId: id, kind: 'extend' });
  assert.equal((await strokes()).length, 1);
});

test('Alt at pen-down draws a plain stroke, with no highlight', async () => {
  await fresh();
  await drawSlowly(line([100, 300], [600, 300], 70));
  const mid = await drawSlowly(line([250, 302], [450, 302], 36), {
    modifiers: ALT,
    during: async () => ({ preview: await studio.call((ib) => ib.oversketchPreview()), img: await shot('alt') }),
  });
  assert.equal(mid.preview.kind, '');
  assert.equal(orange(mid.img, 0, 0, mid.img.width, mid.img.height), 0);
  assert.equal((await strokes()).length, 2);
});

test('the Oversketch toggle turns it off and is remembered after a reload', async () => {
  await fresh();
  const box = studio.page.getByTestId('oversketch-enabled');
  assert.equal(await box.isChecked(), true);
  await box.uncheck();
  await drawSlowly(line([100, 300], [600, 300], 70));
  await drawSlowly(line([250, 302], [450, 302], 36));
  assert.equal((await strokes()).length, 2);
  await studio.reload();
  assert.equal(await studio.page.getByTestId('oversketch-enabled').isChecked(), false);
  assert.equal(await studio.call((ib) => ib.getBrush().oversketch), false);
  await studio.page.getByTestId('oversketch-enabled').check();
  assert.equal(await studio.call((ib) => ib.getBrush().oversketch), true);
});

test('a C with an 8 px gap stays open, a loop closes and fills, and L closes the C', async () => {
  await fresh({ fillClosed: true, fillColor: '#f2c14e' });
  const half = (2 * Math.asin(4 / 60) * 180) / Math.PI / 2;
  await drawSlowly(ring(200, 300, 60, half, 360 - half));    // a C, ends 8 px apart
  await drawSlowly(ring(450, 300, 60, 0, 359));              // a loop
  let img = await shot('c-and-loop');
  let s = await strokes();
  assert.equal(s.length, 2);
  assert.equal(s[0].closed, false, 'the C stays open');
  assert.equal(s[1].closed, true, 'the loop closes');
  const fill = [0xf2, 0xc1, 0x4e];
  const near = (a, b) => a.every((v, i) => Math.abs(v - b[i]) < 12);
  assert.ok(!near(rgbAt(img, 200, 300), fill), 'the C is not filled');
  assert.ok(near(rgbAt(img, 450, 300), fill), 'the loop is filled');
  // Select the C (a tap on its line) and press L.
  await studio.call((ib) => ib.setTool('select'));
  await studio.stroke([{ x: 140, y: 300 }], { pointerType: 'mouse' });  // on the C's line
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
  await studio.page.keyboard.press('l');
  img = await shot('c-closed-by-l');
  s = await strokes();
  assert.equal(s[0].closed, true, 'L closed the C');
  assert.ok(near(rgbAt(img, 200, 330), fill), 'and it is filled');  // beside the pivot handle
  await studio.page.keyboard.press('Control+z');
  s = await strokes();
  assert.equal(s[0].closed, false, 'undo opens it again');
  assert.deepEqual(studio.errors, []);
});
