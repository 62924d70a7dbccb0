// The pen's tilt on paint tips (issue 17): with "Tilt turns tip" and "Tilt stretches tip" set in
// the Brush panel, a stroke drawn with a pen whose azimuth turns has dabs that turn with it and
// stretch with its altitude; off by default the tip stays round. The settings are remembered
// as brush settings and the stroke keeps its tip through saving and opening the project.
// Screenshot: $INK_SHOTS/paint-tilt-turning.png (default /tmp/inkbetween-shots).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { inkHeightAt, startStudio } from './support/studio_page.mjs';

const SHOTS = process.env.INK_SHOTS ?? '/tmp/inkbetween-shots';
let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; fs.mkdirSync(SHOTS, { recursive: true }); });
after(async () => { await run?.close(); });

/// A straight pen stroke from x0 to x1 at y whose azimuth turns from 0 to 90 degrees at an
/// altitude of 30 degrees (tan tiltX = x / z, tan tiltY = y / z of the pen's direction).
function turningPen(x0, x1, y, n = 60) {
  return Array.from({ length: n + 1 }, (_, i) => {
    const az = (Math.PI / 2) * (i / n), lean = 1 / Math.tan(Math.PI / 6);  // horizontal / vertical
    const deg = (v) => (Math.atan(v) * 180) / Math.PI;
    return { x: x0 + ((x1 - x0) * i) / n, y, pressure: 0.5, tiltX: deg(lean * Math.cos(az)), tiltY: deg(lean * Math.sin(az)) };
  });
}

async function freshPaint() {
  await studio.call((ib) => {
    ib.newProject();
    ib.setTool('pen');
    ib.setView({ panX: 0, panY: 0, zoom: 1 });
    ib.setBrush({ color: '#202060', pressure: false, minWidth: 24, maxWidth: 24, stabiliser: 0, kind: 'paint',
      softness: 0.3, spacing: 0.25, jitter: 0, opacity: 1, tiltTurns: false, tiltStretch: 0 });
  });
}

test('off by default, a tilted pen paints a round tip', async () => {
  await freshPaint();
  const style = await studio.call((ib) => ib.getBrushStyle());
  assert.equal(style.tiltTurns, false);
  assert.equal(style.tiltStretch, 0);
  await studio.stroke(turningPen(150, 650, 300));
  const dabs = await studio.call((ib) => ib.dabs(0));
  assert.ok(dabs.length > 50);
  assert.ok(dabs.every((d) => d.stretch === 1), 'no dab is stretched');
});

test('the panel turns and stretches the tip with the pen; the settings and the stroke survive', async () => {
  await freshPaint();
  const page = studio.page;
  await page.getByTestId('brush-tilt-turns').check();
  await page.getByTestId('brush-tilt-stretch').evaluate((el) => { el.value = '1'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  let style = await studio.call((ib) => ib.getBrushStyle());
  assert.equal(style.tiltTurns, true);
  assert.equal(style.tiltStretch, 1);

  await studio.stroke(turningPen(150, 650, 300));
  const dabs = await studio.call((ib) => ib.dabs(0));
  // Altitude 30 degrees: a round nib's footprint is 1 / sin 30 = 2 long.
  for (const d of dabs.slice(2, -2)) {
    const expected = ((d.x - 150) / 500) * (Math.PI / 2);
    assert.ok(Math.abs(d.angle - expected) < 0.08, `dab at x ${d.x.toFixed(1)}: angle ${d.angle.toFixed(3)}, azimuth ${expected.toFixed(3)}`);
    assert.ok(Math.abs(d.stretch - 2) < 0.1, `stretch ${d.stretch}`);  // tilt arrives in whole degrees
  }
  const img = await studio.pixels();
  await fs.promises.writeFile(path.join(SHOTS, 'paint-tilt-turning.png'), await page.screenshot({ clip: studio.box }));
  // Lying along the stroke at its start the tip is long and thin across it; turned across the
  // stroke at its end it is twice as tall.
  const near = inkHeightAt(img, 200, 240, 360), far = inkHeightAt(img, 600, 240, 360);
  assert.ok(far > 1.6 * near, `the line is ${near} px tall near its start and ${far} px near its end`);

  // Saved and opened again: the stroke keeps its tilt (format 6).
  const text = await studio.call((ib) => ib.projectText());
  assert.match(text, /"tiltTurns":true/);
  assert.match(text, /"lean":\[/);
  const reopened = await studio.call((ib, t) => { ib.newProject(); const r = ib.loadProject(t); return { ok: r.ok, dabs: ib.dabs(0) }; }, text);
  assert.ok(reopened.ok);
  assert.equal(reopened.dabs.length, dabs.length);
  for (let k = 0; k < dabs.length; k++) assert.ok(Math.abs(reopened.dabs[k].angle - dabs[k].angle) < 0.01 && Math.abs(reopened.dabs[k].stretch - dabs[k].stretch) < 0.01);

  // Remembered as brush settings: a reload shows them set.
  await studio.reload();
  style = await studio.call((ib) => ib.getBrushStyle());
  assert.equal(style.tiltTurns, true);
  assert.equal(style.tiltStretch, 1);
  assert.equal(await page.getByTestId('brush-tilt-turns').isChecked(), true);
  assert.deepEqual(studio.errors, []);
});
