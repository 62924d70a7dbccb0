// Paint and air brush strokes on the GPU, read back as pixels (issue 6). Strokes are drawn with
// real pen events (pressure off, so the diameter is the brush's maximum width), in black on
// white paper unless said otherwise; coverage is measured in linear light:
// coverage = 1 - linear(pixel), which is what the frame blends in.
// - Paint: two overlapping 50% dabs of one stroke cover 50% (max in the mask), not 75%.
// - Air: ten 5% dabs over a point build up to about 40%; two hundred 0.2% dabs to about 33%
//   (the half-float accumulation keeps what 8 bits would round away).
// - Linear light: cyan over red at 50% gives about (188, 188, 188), for paint and solid strokes.
// - A stroke moved by a quarter pixel renders slightly differently, not identically and not
//   as if moved a whole pixel.
// - Draw calls do not depend on the number of dabs.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, line, rgbAt, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const linear = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
const coverageAt = (img, x, y) => 1 - linear(rgbAt(img, x, y)[0]);

/// A fresh project at zoom 1, the pen set to `brush` (core names: kind, softness, spacing,
/// flowRate, jitter, opacity) at `width` px and `color`.
async function freshBrush(brush, { width = 40, color = '#000000' } = {}) {
  const r = await studio.call((ib, a) => {
    ib.newProject();
    ib.setTool('pen');
    ib.setView({ panX: 0, panY: 0, zoom: 1 });
    ib.setBrush({ color: a.color, pressure: false, minWidth: a.width, maxWidth: a.width, stabiliser: 0 });
    return ib.setBrushStyle({ softness: 0, jitter: 0, flowRate: 0, tipId: '', ...a.brush });
  }, { brush, width, color });
  assert.ok(r.ok, r.error);
}

/// Dabs covering (x, y) by more than a pixel inside their radius.
const dabsOver = (dabs, x, y) => dabs.filter((d) => Math.hypot(d.x - x, d.y - y) < d.radius - 1);
/// Coverage of a hard round dab at (x, y): full inside, a one-pixel ramp across its rim.
const hardCover = (d, x, y) => Math.min(1, Math.max(0, d.radius + 0.5 - Math.hypot(d.x - x, d.y - y)));

test('two overlapping 50% dabs of one paintbrush stroke cover 50%, not 75%', async () => {
  await freshBrush({ kind: 'paint', spacing: 0.6, opacity: 0.5 });
  await studio.stroke(line([200, 300], [500, 300], 30));
  const dabs = await studio.call((ib) => ib.dabs(0));
  assert.ok(dabs.length >= 8, `${dabs.length} dabs`);
  const img = await studio.pixels();
  const [a, b] = [dabs[3], dabs[4]];
  assert.ok(Math.abs(a.opacity - 0.5) < 0.01 && Math.abs(b.opacity - 0.5) < 0.01, 'both dabs at 50%');
  const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  assert.equal(dabsOver(dabs, mid.x, mid.y).length, 2, 'the point between them lies under exactly two dabs');
  const covered = coverageAt(img, mid.x, mid.y);
  assert.ok(Math.abs(covered - 0.5) < 0.03, `coverage ${covered.toFixed(3)} where two 50% dabs overlap`);
  assert.ok(Math.abs(coverageAt(img, a.x, a.y + a.radius * 0.5) - 0.5) < 0.03, 'a single dab covers 50% too');
  assert.deepEqual(studio.errors, []);
});

test('ten 5% airbrush dabs over a point build up to about 40%', async () => {
  await freshBrush({ kind: 'air', spacing: 0.1, opacity: 0.05 });
  await studio.stroke(line([200, 300], [500, 300], 30));
  const dabs = await studio.call((ib) => ib.dabs(0));
  const img = await studio.pixels();
  const at = dabs[Math.floor(dabs.length / 2)];
  const over = dabsOver(dabs, at.x, at.y);
  assert.ok(over.length >= 9 && over.length <= 11, `${over.length} dabs over the point`);
  const expected = 1 - dabs.reduce((k, d) => k * (1 - d.opacity * hardCover(d, at.x, at.y)), 1);
  const covered = coverageAt(img, at.x, at.y);
  assert.ok(Math.abs(covered - expected) < 0.03, `coverage ${covered.toFixed(3)}, dabs give ${expected.toFixed(3)}`);
  assert.ok(Math.abs(covered - 0.4) < 0.05, `coverage ${covered.toFixed(3)} is about 40%`);
});

test('two hundred 0.2% airbrush dabs build up to about 33%, not to nothing', async () => {
  await freshBrush({ kind: 'air', spacing: 0.005, opacity: 0.002 });
  await studio.stroke(line([200, 300], [500, 300], 30));
  const dabs = await studio.call((ib) => ib.dabs(0));
  const img = await studio.pixels();
  const at = dabs[Math.floor(dabs.length / 2)];
  const over = dabsOver(dabs, at.x, at.y);
  assert.ok(over.length >= 190 && over.length <= 200, `${over.length} dabs over the point`);
  const covered = coverageAt(img, at.x, at.y);
  assert.ok(Math.abs(covered - 0.33) < 0.04, `coverage ${covered.toFixed(3)} is about 33%`);
});

test('cyan over red at 50% gives about (188, 188, 188): blended in linear light', async () => {
  for (const kind of ['paint', 'solid']) {
    await freshBrush({ kind: 'solid', opacity: 1 }, { color: '#ff0000' });
    await studio.stroke(line([200, 300], [500, 300], 30));
    await studio.call((ib, k) => {
      ib.setBrush({ color: '#00ffff' });
      return ib.setBrushStyle({ kind: k, opacity: 0.5, spacing: 0.25 });
    }, kind);
    await studio.stroke(line([350, 150], [350, 450], 30));
    const img = await studio.pixels();
    const [r, g, b] = rgbAt(img, 350, 300);
    for (const [name, v] of [['red', r], ['green', g], ['blue', b]])
      assert.ok(Math.abs(v - 188) <= 4, `${kind}: ${name} ${v} in (${r}, ${g}, ${b}), not about 188`);
    assert.deepEqual(rgbAt(img, 250, 300), [255, 0, 0], `${kind}: the red stroke alone stays red`);
  }
});

/// Sum over pixels of |a - b| (red channel), b shifted right by `dx` whole pixels.
function totalDifference(a, b, dx = 0) {
  let sum = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = Math.max(0, dx); x < a.width; x++) sum += Math.abs(a.data[(y * a.width + x) * 4] - b.data[(y * b.width + x - dx) * 4]);
  }
  return sum;
}

test('a paint stroke moved by a quarter pixel renders slightly differently, not a whole pixel away', async () => {
  await freshBrush({ kind: 'paint', spacing: 0.25, opacity: 1, softness: 0.3 }, { width: 16 });
  await studio.stroke(line([200, 300], [500, 340], 30));
  const before = await studio.pixels();
  await studio.call((ib) => { ib.selectAll(); ib.transformSelection({ dx: 0.25 }); ib.clearSelection(); });
  const moved = await studio.pixels();
  assert.ok(differingPixels(before, moved, 0) > 100, 'the moved stroke does not render identically');
  const quarter = totalDifference(moved, before);
  const whole = totalDifference(before, before, 1);
  assert.ok(quarter > 0.1 * whole && quarter < 0.5 * whole,
    `moved by a quarter pixel: difference ${quarter}, a whole pixel gives ${whole}`);
  assert.ok(totalDifference(moved, before, 1) > quarter, 'closer to where it was than to a whole pixel on');
});

test('draw calls do not depend on the number of dabs', async () => {
  const callsFor = async (length) => {
    await freshBrush({ kind: 'air', spacing: 0.05, opacity: 0.1 }, { width: 20 });
    await studio.stroke(line([100, 300], [100 + length, 300], 30));
    return studio.stats();
  };
  const short = await callsFor(20), long = await callsFor(700);
  assert.ok(long.dabs > 10 * short.dabs, `${short.dabs} and ${long.dabs} dabs`);
  assert.equal(long.gpuDrawCalls, short.gpuDrawCalls, 'the same draw calls');
  assert.ok(short.gpuDrawCalls <= 4, `${short.gpuDrawCalls} draw calls for one brush stroke`);
});
