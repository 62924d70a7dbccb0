// Occlusion, not ghosts, in the real browser: the house turning, through its camera orbit and
// through the middle of its grid of extremes (four surrounding extremes, with the sliders). In
// every picture, a pixel inside a face drawn whole (visible in every surrounding extreme) shows
// that face's own fill: a face that is fading out (hidden in some surrounding extreme) never
// shows over it, not even faintly. Today's main failed it inside the grid, where the nearest
// extreme drew the fading side wall and roof over the faces in front.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { mkdirSync, writeFileSync } from 'node:fs';

import { startStudio } from './support/studio_page.mjs';

const root = new URL('../../', import.meta.url).pathname;
const houseText = readFileSync(join(root, 'public/examples/house.inkbetween.json'), 'utf8');
const SHOTS = process.env.INK_SHOTS;  // a directory: the pictures looked at are written there

let run, studio;
before(async () => { run = await startStudio({ width: 1000, height: 900 }); studio = run.studio; });
after(async () => { await run?.close(); });

// Every curve's fill colour, as 0..255 sRGB, by id (the house keeps one fill per curve).
const fills = new Map();
for (const e of JSON.parse(houseText).models[0].extremes)
  for (const c of e.curves) if (c.style.fill) fills.set(c.id, c.style.fill.slice(0, 3).map((v) => Math.round(v * 255)));

// The drawing shown as rings of points on the canvas (CSS px = device px here), back to front.
async function shownRings() {
  const { paths, view } = await studio.call((ib) => {
    const out = [];
    for (let i = 0; ; i++) {
      const p = ib.drawingPath(i);
      if (!p) break;
      out.push({ id: p.id, points: [...p.points], widths: [...p.widths], opacity: p.opacity });
    }
    return { paths: out, view: ib.getView() };
  });
  assert.equal(view.rotation, 0);
  const toCanvas = (x, y) => [view.panX + x * view.zoom, view.panY + y * view.zoom];
  return paths.map((p) => {
    const ring = [];
    for (let k = 0; k + 7 < p.points.length; k += 6) {
      const q = [0, 1, 2, 3].map((j) => [p.points[k + 2 * j], p.points[k + 2 * j + 1]]);
      for (let s = 0; s < 12; s++) {
        const t = s / 12, u = 1 - t;
        const b = (d) => u * u * u * q[0][d] + 3 * u * u * t * q[1][d] + 3 * u * t * t * q[2][d] + t * t * t * q[3][d];
        ring.push(toCanvas(b(0), b(1)));
      }
    }
    return { id: p.id, ring, half: (Math.max(...p.widths) / 2) * view.zoom, whole: p.opacity > 0.999 };
  });
}

function inside(ring, x, y) {
  let c = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [xi, yi] = ring[i], [xj, yj] = ring[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) c = !c;
  }
  return c;
}

function distance(ring, x, y) {
  let best = Infinity;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [ax, ay] = ring[j], dx = ring[i][0] - ax, dy = ring[i][1] - ay, l = dx * dx + dy * dy;
    const t = l > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

// Pixels inside whole faces whose colour is not the fill of the topmost whole face there
// (a fading face, or its outline, drawn over it). Pixels within 3 px of a whole face's outline
// are left out (antialiasing).
async function ghostsIn(what) {
  const rings = await shownRings();
  const img = await studio.pixels();
  const whole = rings.filter((r) => r.whole && fills.has(r.id));
  const fading = rings.filter((r) => !r.whole).map((r) => r.id);
  let checked = 0;
  const bad = [];
  for (let y = 0; y < img.height; y += 2) {
    for (let x = 0; x < img.width; x += 2) {
      let top = null;
      for (const r of whole) if (inside(r.ring, x, y)) top = r;
      if (!top || whole.some((r) => distance(r.ring, x, y) < r.half + 3)) continue;
      checked++;
      const o = 4 * (y * img.width + x), want = fills.get(top.id);
      const got = [img.data[o], img.data[o + 1], img.data[o + 2]];
      if (got.some((v, i) => Math.abs(v - want[i]) > 3)) bad.push({ x, y, face: top.id, got, want });
    }
  }
  if (SHOTS && (bad.length || /frame (30|60)|yaw 20/.test(what))) {
    mkdirSync(SHOTS, { recursive: true });
    const png = await studio.page.screenshot({ clip: studio.box });
    writeFileSync(join(SHOTS, `${what.replace(/[^a-z0-9]+/gi, '_')}.png`), png);
  }
  return { checked, bad, fading };
}

test('through the camera orbit no fading face shows inside a face drawn whole', async () => {
  assert.ok((await studio.call((ib, t) => ib.loadProject(t), houseText)).ok);
  await studio.call((ib) => ib.setCameraView(true));
  let fadingSeen = 0;
  for (let frame = 0; frame < 72; frame += 3) {
    await studio.call((ib, n) => ib.goToFrame(n), frame);
    const { checked, bad, fading } = await ghostsIn(`frame ${frame}`);
    fadingSeen += fading.length;
    assert.ok(checked > 1500, `frame ${frame}: the faces drawn whole are checked (${checked} px)`);
    assert.equal(bad.length, 0, `frame ${frame}: ${bad.length} of ${checked} px show a fading face over a whole one ` +
      `(fading: ${fading}), e.g. ${JSON.stringify(bad.slice(0, 3))}`);
  }
  assert.ok(fadingSeen > 20, `the orbit passes faces that fade (${fadingSeen})`);
});

test('inside the grid of extremes (four surrounding) no fading face shows inside a face drawn whole', async () => {
  assert.ok((await studio.call((ib, t) => ib.loadProject(t), houseText)).ok);
  assert.ok(await studio.call((ib) => ib.selectModel('house')));
  await studio.call((ib) => ib.setView({ panX: -50, panY: 0, zoom: 1 }));
  for (const yaw of [5, 12, 20, 25]) {
    for (const pitch of [7.5, 15, 22.5, 30, 37.5]) {
      await studio.call((ib, [y, p]) => { ib.setChannel('yaw', y); ib.setChannel('pitch', p); }, [yaw, pitch]);
      const sliders = await studio.call((ib) => ib.sliders());
      assert.equal(sliders.editing, '', `yaw ${yaw} pitch ${pitch} is an in-between`);
      const { checked, bad, fading } = await ghostsIn(`yaw ${yaw} pitch ${pitch}`);
      assert.ok(checked > 1500, `yaw ${yaw} pitch ${pitch}: checked ${checked} px`);
      assert.ok(fading.length > 0, `yaw ${yaw} pitch ${pitch}: some face fades`);
      assert.equal(bad.length, 0, `yaw ${yaw} pitch ${pitch}: ${bad.length} of ${checked} px show a fading face over a ` +
        `whole one (fading: ${fading}), e.g. ${JSON.stringify(bad.slice(0, 3))}`);
    }
  }
});
