// Soft paint without banding (issue 17): a straight paint stroke read back as pixels along its
// length at several offsets across it must not vary (dab banding, scalloped edges), for every
// softness the animator is likely to pick and the Spacing slider's minimum, default and
// maximum, at zoom 1 and 4; its profile across falls monotonely from the centre to the edge;
// jitter wobbles the line without breaking it into beads. Variation is counted in levels (of
// 255) of coverage in linear light, what the frame blends in: at most 1, which is under 1 level
// of the sRGB pixel wherever the stroke is lighter than dark grey (near black sRGB is steep:
// the rim of a hard black stroke varies by up to 5 sRGB levels, 0.2% of coverage). Screenshots go to
// $INK_SHOTS (default /tmp/inkbetween-shots) to be looked at.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { line, rgbAt, startStudio } from './support/studio_page.mjs';

const SHOTS = process.env.INK_SHOTS ?? '/tmp/inkbetween-shots';
let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; fs.mkdirSync(SHOTS, { recursive: true }); });
after(async () => { await run?.close(); });

const linear = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
const WIDTH = 40;                 // scene px: the brush's diameter
const SPACINGS = [0.05, 0.25, 1]; // the Spacing slider's min, default and max (public/index.html)

async function paintStroke({ softness, spacing, jitter = 0 }) {
  const r = await studio.call((ib, a) => {
    ib.newProject();
    ib.setTool('pen');
    ib.setView({ panX: 0, panY: 0, zoom: 1 });
    ib.setBrush({ color: '#000000', pressure: false, minWidth: a.width, maxWidth: a.width, stabiliser: 0 });
    return ib.setBrushStyle({ kind: 'paint', softness: a.softness, spacing: a.spacing, jitter: a.jitter, flowRate: 0,
      opacity: 1, tipId: '' });
  }, { softness, spacing, jitter, width: WIDTH });
  assert.ok(r.ok, r.error);
  await studio.stroke(line([150, 300], [650, 300], 60));
}

/// Red channel along row y from x0 to x1 (device px).
function row(img, y, x0, x1) {
  const out = [];
  for (let x = x0; x <= x1; x++) out.push(rgbAt(img, x, y)[0]);
  return out;
}

/// The largest along-stroke variation, in levels of linear coverage, over rows at fractions of
/// the radius across it (and the sRGB levels of that row, for the message).
function banding(img, { cx0, cx1, cy, radiusPx }) {
  let worst = { spread: 0, at: 0, srgb: 0 };
  for (const f of [0, 0.25, 0.5, 0.7, 0.85, 0.95]) {
    const values = row(img, cy + f * radiusPx, cx0, cx1);
    const cover = values.map((v) => 255 * (1 - linear(v)));
    const spread = Math.max(...cover) - Math.min(...cover);
    if (spread > worst.spread) worst = { spread, at: f, srgb: Math.max(...values) - Math.min(...values) };
  }
  return worst;
}

function profileIsMonotone(img, x, cy, radiusPx) {
  let previous = -1;
  for (let y = Math.round(cy); y <= cy + radiusPx + 3; y++) {
    const v = rgbAt(img, x, y)[0];
    if (v < previous - 1) return `falls from ${previous} to ${v} at ${y - cy} px from the centre`;
    previous = Math.max(previous, v);
  }
  return '';
}

for (const softness of [0, 0.5, 0.8, 1]) {
  test(`a paint stroke of softness ${softness} has no bands and no scallops at any spacing, at zoom 1 and 4`, async () => {
    for (const spacing of SPACINGS) {
      await paintStroke({ softness, spacing });
      const at1 = await studio.pixels();
      const one = banding(at1, { cx0: 250, cx1: 550, cy: 300, radiusPx: WIDTH / 2 });
      assert.ok(one.spread <= 1, `zoom 1, spacing ${spacing}: ${one.spread.toFixed(2)} levels of coverage (${one.srgb} of sRGB) along the stroke at ${one.at} of the radius`);
      assert.equal(profileIsMonotone(at1, 400, 300, WIDTH / 2), '', `zoom 1, spacing ${spacing}`);
      // Zoom 4 about scene (400, 300) at the canvas's (400, 300): device = scene * 4 - 1200, - 900.
      await studio.call((ib) => ib.setView({ panX: -1200, panY: -900, zoom: 4 }));
      const at4 = await studio.pixels();
      if (softness === 0.8 || softness === 0) {
        await fs.promises.writeFile(path.join(SHOTS, `paint-soft${softness}-spacing${spacing}-4x.png`),
          await studio.page.screenshot({ clip: studio.box }));
      }
      const four = banding(at4, { cx0: 100, cx1: at4.width - 10, cy: 300, radiusPx: 2 * WIDTH });
      assert.ok(four.spread <= 1, `zoom 4, spacing ${spacing}: ${four.spread.toFixed(2)} levels of coverage (${four.srgb} of sRGB) along the stroke at ${four.at} of the radius`);
      assert.equal(profileIsMonotone(at4, 400, 300, 2 * WIDTH), '', `zoom 4, spacing ${spacing}`);
    }
    assert.deepEqual(studio.errors, []);
  });
}

test('a soft stroke fades from its centre to its edge, a hard one keeps full paint to a sharp rim', async () => {
  await paintStroke({ softness: 0.8, spacing: 0.25 });
  let img = await studio.pixels();
  const soft = [0, 5, 10, 15, 19].map((d) => rgbAt(img, 400, 300 + d)[0]);
  assert.ok(soft[0] <= 2 && soft[2] > 40 && soft[4] > soft[3], `soft profile ${soft}`);
  await paintStroke({ softness: 0, spacing: 0.25 });
  img = await studio.pixels();
  const hard = [0, 10, 18, 22].map((d) => rgbAt(img, 400, 300 + d)[0]);
  assert.ok(hard[0] <= 2 && hard[1] <= 2 && hard[2] <= 2 && hard[3] >= 250, `hard profile ${hard}`);
});

test('jitter wobbles a soft stroke without breaking it into beads', async () => {
  for (const spacing of SPACINGS) {
    await paintStroke({ softness: 0.8, spacing, jitter: 0.5 });
    const img = await studio.pixels();
    await fs.promises.writeFile(path.join(SHOTS, `paint-soft0.8-jitter0.5-spacing${spacing}.png`),
      await studio.page.screenshot({ clip: studio.box }));
    // The centre row stays within half a radius of the wobbling line, so it never comes out
    // pale (a bead's gap would show the paper there).
    const centre = row(img, 300, 220, 580).map((v) => 1 - linear(v));  // coverage, in linear light
    const least = Math.min(...centre);
    assert.ok(least > 0.5, `spacing ${spacing}: the centre row thins to ${least.toFixed(2)} coverage`);
  }
});
