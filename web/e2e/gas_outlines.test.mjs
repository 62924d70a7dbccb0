// Common outlines (dissertation 9.3.3) in the real browser's pixels: two smoke puffs of one
// phenomenon, at one depth (one bucket) and overlapping. With common outlines no outline
// shows where they overlap (each puff's outline inside the other is covered by its interior)
// while both show outside; with Each the front puff's outline shows over the puff behind.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { startStudio, rgbAt } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio({ width: 1000, height: 900 }); studio = run.studio; });
after(async () => { await run?.close(); });

const curve = (id, points, closed, style) => ({
  id, device: 'mouse', closed, visible: true, style,
  path: { points: points.flat(), widths: points.map(() => 4), alphas: points.map(() => 1) },
});
const circle = (r) => {
  const k = 0.5523 * r;
  return [[r, 0], [r, k], [k, r], [0, r], [-k, r], [-r, k], [-r, 0], [-r, -k], [-k, -r], [0, -r], [k, -r], [r, -k], [r, 0]];
};
const line = (x) => [[x, 0], [x, -20], [x, -40], [x, -60]];
const yawPitch = [{ id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
  { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 }];
const ink = { color: [0, 0, 0, 1], pressure: { enabled: false, minWidth: 4, maxWidth: 4, gamma: 1 } };

// A phenomenon whose path rises 60 px straight up, 2 px wide and flat (depthScale 0: every
// particle at one depth), two particles a life (2 s at 30 px/s) apart by half: at 2.5 s they
// are 30 px apart, puffs of radius 40 drawn black with a light blue fill.
function project(outlines) {
  return JSON.stringify({
    format: 'inkbetween', version: 10, name: 'puffs', paper: [1, 1, 1, 1], nextId: 100,
    sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [],
    models: [
      { id: 'puff', name: 'puff', blend: 'linear', channels: yawPitch, parts: [], groups: [],
        extremes: [{ id: 'e1', coords: [0, 0], curves: [curve('cloud', circle(40), true, { ...ink, fill: [0.6, 0.8, 1, 1] })] }] },
      { id: 'smoke', name: 'smoke', blend: 'linear',
        channels: [...yawPitch, { id: 'age', name: 'Age', kind: 'custom', min: 0, max: 100, default: 0 }],
        parts: [{ id: 'a', name: 'Boundary A', curves: ['ba'] }, { id: 'b', name: 'Boundary B', curves: ['bb'] },
          { id: 'acc', name: 'Acceleration', curves: [] }],
        groups: [],
        extremes: [{ id: 'e2', coords: [0, 0, 0], curves: [curve('ba', line(-1), false, ink), curve('bb', line(1), false, ink)] }],
        gas: { boundaryA: 'a', boundaryB: 'b', acceleration: 'acc', emission: 'count', count: 2, speed: 30,
          depthScale: 0, speedDeviation: 0, orientationDeviation: 0, components: ['puff'], outlines } },
    ],
    scene: { instances: [{ id: 'i1', model: 'smoke', position: [300, 300, 0], orientation: [0, 0, 0], channels: {} }],
      camera: { position: [0, 0, -1000], orientation: [0, 0, 0], zoom: 1,
        output: { width: 1280, height: 720, background: 'paper', safeArea: true } } },
    timeline: { fps: 24, frameCount: 72, tracks: [] },
    groups: [], deform: { cellsX: 8, cellsY: 8, segments: 8, local: true, reach: 80 }, tips: [],
  });
}

// The puffs shown at 2.5 s: their centres and radius on the canvas (device px = CSS px here).
async function puffsAt(frame) {
  await studio.call((ib, n) => ib.goToFrame(n), frame);
  await studio.settle();
  const { paths, view } = await studio.call((ib) => {
    const out = [];
    for (let i = 0; ; i++) {
      const p = ib.drawingPath(i);
      if (!p) break;
      out.push({ id: p.id, points: [...p.points] });
    }
    return { paths: out, view: ib.getView() };
  });
  const puffs = [];
  for (const p of paths.filter((q) => q.id === 'cloud')) {
    const xs = p.points.filter((_, i) => i % 2 === 0), ys = p.points.filter((_, i) => i % 2 === 1);
    const c = [(Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2];
    const r = (Math.max(...xs) - Math.min(...xs)) / 2;
    const canvas = [view.panX + c[0] * view.zoom, view.panY + c[1] * view.zoom];
    if (!puffs.some((q) => Math.hypot(q.c[0] - canvas[0], q.c[1] - canvas[1]) < 1)) puffs.push({ c: canvas, r: r * view.zoom });
  }
  return puffs;
}

const dark = (rgb) => 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] < 110;

// The runs of outline (dark pixels) along the line through both puffs' centres, from well outside
// the one to well outside the other: where a puff's outline crosses that line and shows.
async function outlineRuns(outlines) {
  assert.ok((await studio.call((ib, t) => ib.loadProject(t), project(outlines))).ok);
  await studio.call((ib) => { ib.setCameraView(true); ib.setView({ panX: 0, panY: 0, zoom: 1 }); });
  const puffs = await puffsAt(60);
  assert.equal(puffs.length, 2, 'two puffs');
  const [p, q] = puffs;
  const d = Math.hypot(q.c[0] - p.c[0], q.c[1] - p.c[1]);
  assert.ok(d > 10 && d < p.r, `the puffs overlap (${d.toFixed(1)} px apart, radius ${p.r.toFixed(1)})`);
  const img = await studio.pixels();
  const ux = (q.c[0] - p.c[0]) / d, uy = (q.c[1] - p.c[1]) / d;
  const from = -(p.r + 20), to = d + q.r + 20;
  const runs = [];
  let inRun = false;
  for (let t = from; t <= to; t += 0.5) {
    const isDark = dark(rgbAt(img, p.c[0] + t * ux, p.c[1] + t * uy));
    if (isDark && !inRun) runs.push(t);
    inRun = isDark;
  }
  return { runs, p, q, d };
}

test('common outlines: no outline where two puffs of one bucket overlap, one outline around both', async () => {
  const { runs, p, d, q } = await outlineRuns('common');
  // The outer edge of each puff, and nothing between: the outlines inside the other puff are covered.
  assert.equal(runs.length, 2, `outline runs at ${runs.map((t) => t.toFixed(1))} (centres 0 and ${d.toFixed(1)}, radius ${p.r.toFixed(1)})`);
  assert.ok(runs[0] < -p.r + 6 && runs[1] > d + q.r - 8, `the runs are the outer edges: ${runs.map((t) => t.toFixed(1))}`);
});

test('each: the front puff\'s outline shows over the puff behind it', async () => {
  const { runs, p, d } = await outlineRuns('each');
  // The two outer edges and, between them, the front puff's edge drawn over the puff behind.
  assert.equal(runs.length, 3, `outline runs at ${runs.map((t) => t.toFixed(1))} (centres 0 and ${d.toFixed(1)}, radius ${p.r.toFixed(1)})`);
  assert.deepEqual(studio.errors, []);
});
