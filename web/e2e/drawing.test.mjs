// Drawing with a pen in the real browser: ink appears where the pen went, width follows
// pressure, a mouse draws at constant width, and draw calls do not grow with the drawing.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { inkCount, inkHeightAt, line, rgbAt, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

test('the page opens on white paper with nothing drawn', async () => {
  const img = await studio.pixels();
  assert.equal(inkCount(img), 0);
  const o = (10 * img.width + 10) * 4;
  assert.deepEqual([...img.data.subarray(o, o + 3)], [255, 255, 255]);
  assert.equal((await studio.stats()).strokes, 0);
  assert.deepEqual(studio.errors, []);
});

test('a pen stroke leaves ink where the pen went and nowhere else', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 2, maxWidth: 8 }); });
  await studio.stroke(line([100, 150], [400, 150], 60, 0.6));
  const img = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 1);
  assert.ok(inkCount(img, 110, 140, 390, 160) > 300, 'ink along the stroke');
  assert.equal(inkCount(img, 0, 0, img.width, 120), 0, 'nothing above it');
  assert.equal(inkCount(img, 0, 180, img.width, img.height), 0, 'nothing below it');
  assert.equal(inkCount(img, 420, 0, img.width, img.height), 0, 'nothing beyond its end');
});

test('the stroke is as wide as the pen pressed: light start thin, heavy end wide', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ minWidth: 1, maxWidth: 24, pressure: true, gamma: 1 }); });
  await studio.stroke(line([100, 300], [600, 300], 100, 0.05, 1));
  const img = await studio.pixels();
  const light = inkHeightAt(img, 150, 260, 340);
  const heavy = inkHeightAt(img, 550, 260, 340);
  assert.ok(light >= 1, `some ink at the light end (${light})`);
  assert.ok(heavy >= light + 8, `heavy end ${heavy}px wider than light end ${light}px`);
});

test('a mouse draws at constant width whatever pressure it reports', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ minWidth: 1, maxWidth: 12 }); });
  await studio.stroke(line([100, 400], [600, 400], 100, 0.05, 1), { pointerType: 'mouse' });
  const img = await studio.pixels();
  const a = inkHeightAt(img, 150, 370, 430);
  const b = inkHeightAt(img, 550, 370, 430);
  assert.ok(a >= 8, `mouse stroke is max width (${a})`);
  assert.ok(Math.abs(a - b) <= 1, `constant width: ${a} vs ${b}`);
});

test('draw calls stay within 8 however many strokes there are', async () => {
  await studio.call((ib) => ib.newProject());
  for (let i = 0; i < 60; i++) {
    const y = 30 + (i % 30) * 19, x = i < 30 ? 60 : 480;
    await studio.stroke(line([x, y], [x + 380, y + 6], 8, 0.5));
  }
  const s = await studio.call((ib) => ib.renderNow());
  assert.equal(s.strokes, 60);
  assert.ok(s.drawCalls >= 1 && s.drawCalls <= 8, `drawCalls ${s.drawCalls}`);
});

test('zooming doubles the drawn size about the cursor', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setView({ panX: 0, panY: 0, zoom: 1 }); ib.setBrush({ minWidth: 4, maxWidth: 4 }); });
  await studio.stroke(line([100, 100], [200, 100], 20, 0.5));
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 2 }));
  const img = await studio.pixels();
  assert.ok(inkCount(img, 300, 180, 400, 220) > 100, 'at zoom 2 the stroke reaches x = 400');
  assert.equal(inkCount(img, 0, 0, img.width, 150), 0);
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 1 }));
});

test('every pen sample reaches the core once, with its pressure and tilt', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ stabiliser: 0 }); });
  const sent = line([100, 500], [700, 520], 80, 0.1, 0.9);
  await studio.stroke(sent);
  const project = await studio.call((ib) => ib.getProject());
  const layout = project.sampleLayout ?? ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'];
  const flat = project.strokes[0].samples;
  const at = (i, key) => flat[i * layout.length + layout.indexOf(key)];
  const n = flat.length / layout.length;
  assert.ok(n === sent.length || n === sent.length + 1, `${n} samples stored for ${sent.length} sent`);
  for (let i = 0; i < sent.length; i++) {
    assert.ok(Math.abs(at(i, 'x') - sent[i].x) < 0.51, `sample ${i} x ${at(i, 'x')} vs ${sent[i].x}`);
    assert.ok(Math.abs(at(i, 'pressure') - sent[i].pressure) < 0.01, `sample ${i} pressure`);
    assert.equal(Math.round(at(i, 'tiltX')), 20);
    assert.equal(Math.round(at(i, 'tiltY')), -10);
  }
});

test('a translucent fill inside another shows that fill through it, and a shape under it stays hidden', async () => {
  // Two closed strokes drawn with the pen, filled; the inner one's fill made translucent in the
  // file (in-betweens fade fills the same way). Filled shapes never cut holes in each other.
  const ring = (cx, cy, r, n = 48) => Array.from({ length: n + 1 }, (_, i) => {
    const t = (2 * Math.PI * i) / n;
    return { x: cx + r * Math.cos(t), y: cy + r * Math.sin(t), pressure: 0.5 };
  });
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ minWidth: 3, maxWidth: 3, stabiliser: 0, fillClosed: true, fillColor: '#ff0000' }); });
  await studio.stroke(ring(300, 300, 150));
  await studio.call((ib) => ib.setBrush({ fillColor: '#0000ff' }));
  await studio.stroke(ring(300, 300, 50));
  const project = await studio.call((ib) => ib.getProject());
  assert.equal(project.strokes.length, 2);
  assert.ok(project.strokes.every((s) => s.closed && s.style.fill), 'both strokes closed and filled');
  const paint = async (strokes) => {
    assert.equal((await studio.call((ib, t) => ib.loadProject(t), JSON.stringify({ ...project, strokes }))).ok, true);
    return rgbAt(await studio.pixels(), 300, 300);
  };
  const [outer, inner] = project.strokes;
  const faint = { ...inner, style: { ...inner.style, fill: [0, 0, 1, 0.3] } };
  const [r, g, b] = await paint([outer, faint]);
  assert.ok(r > 150 && g < 60 && b > 60, `red under 30% blue, not white paper: ${[r, g, b]}`);
  const [r2, g2, b2] = await paint([faint, outer]);
  assert.ok(r2 > 240 && g2 < 20 && b2 < 20, `the inner shape drawn first is under the red one: ${[r2, g2, b2]}`);
});
