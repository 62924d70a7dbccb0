// Regenerates public/examples/butterfly.inkbetween.json through the wasm core (after building
// the app module): `node web/tools/make_brush_example.mjs`.
// A butterfly painted with the paint and air brushes, with two extremes on a custom channel
// "wings closed": 0 = wings spread flat, 100 = wings folded up towards the viewer (each wing
// turned 72° about the body). Every curve is painted with synthetic pen samples through the
// panel's own brush settings (web/src/brush.js), so the core fits it and gives it its brush,
// seed and airbrush flow as it would a hand-painted one; the same ids in both extremes. An
// instance flaps twice a second, keyed on the channel.
import { writeFileSync } from 'node:fs';

import { applyBrush, DEFAULT_BRUSH, mergeBrush } from '../src/brush.js';
import { Phase, RecordQueue } from '../src/records.js';
import { loadCore, root } from '../test/support/load_core.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);
const CENTRE = [350, 320];  // the middle of the studio's paper at its default size
const FOLDED = 72;  // degrees each wing turns about the body at "wings closed" = 100
const rad = (d) => (d * Math.PI) / 180;

// Wing outlines of the right side in model px (x right of the body, y down); the left is mirrored.
const FOREWING = [[4, -8], [30, -70], [90, -118], [150, -126], [176, -106], [168, -62], [118, -20], [40, 6]];
const HINDWING = [[6, 8], [70, 4], [122, 30], [134, 76], [104, 118], [56, 124], [22, 84], [4, 30]];

/// Horizontal zig-zag rows `step` px apart across a polygon (the base coat of a wing).
function zigzag(poly, step) {
  const ys = poly.map((p) => p[1]);
  const rows = [];
  for (let y = Math.min(...ys) + step / 2; y < Math.max(...ys); y += step) {
    const xs = [];
    poly.forEach((a, i) => {
      const b = poly[(i + 1) % poly.length];
      if ((a[1] <= y) !== (b[1] <= y)) xs.push(a[0] + ((y - a[1]) / (b[1] - a[1])) * (b[0] - a[0]));
    });
    if (xs.length < 2) continue;
    const [lo, hi] = [Math.min(...xs) + step * 0.4, Math.max(...xs) - step * 0.4];
    if (hi > lo) rows.push(rows.length % 2 ? [[hi, y], [lo, y]] : [[lo, y], [hi, y]]);
  }
  return rows.flat();
}

/// The outer edge of a polygon: every vertex but the two at the body, in order.
const outerEdge = (poly) => poly.slice(1, -1);

/// Pen samples every ~3 px along a polyline (x, y), all at one pressure.
function samples(points, pressure) {
  const out = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const [a, b] = [points[i], points[i + 1]];
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / 3));
    for (let k = 0; k < n; k++) out.push([a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n, pressure]);
  }
  out.push([...points.at(-1), pressure]);
  return out;
}

/// A wing point seen with the wings turned `angle` degrees about the body: x shrinks, the wing
/// comes towards the viewer (z < 0). `side` is +1 right, -1 left.
function place([x, y], side, angle) {
  return [CENTRE[0] + side * x * Math.cos(rad(angle)), CENTRE[1] + y, -x * Math.sin(rad(angle))];
}

// Every curve of the butterfly: what it is painted with and its model-space path.
function curves() {
  const list = [];
  for (const [side, s] of [[-1, 'left'], [1, 'right']]) {
    const wing = { side };
    list.push(
      { ...wing, id: `hindwing-${s}`, path: zigzag(HINDWING, 16), brush: { kind: 'paint', color: '#f29b38', opacity: 0.9, maxWidth: 24, softness: 0.15 } },
      { ...wing, id: `forewing-${s}`, path: zigzag(FOREWING, 16), brush: { kind: 'paint', color: '#e0621b', opacity: 0.9, maxWidth: 24, softness: 0.15 } },
      { ...wing, id: `forewing-glow-${s}`, path: [[30, -30], [80, -60], [120, -70]], brush: { kind: 'air', color: '#ffd27a', opacity: 0.35, maxWidth: 40, softness: 1, spacing: 0.15 } },
      { ...wing, id: `hindwing-edge-${s}`, path: outerEdge(HINDWING), brush: { kind: 'paint', color: '#2a1810', opacity: 0.85, maxWidth: 9, softness: 0.3, jitter: 0.15 } },
      { ...wing, id: `forewing-edge-${s}`, path: outerEdge(FOREWING), brush: { kind: 'paint', color: '#2a1810', opacity: 0.85, maxWidth: 10, softness: 0.3, jitter: 0.15 } },
      { ...wing, id: `spot-${s}`, path: [[146, -104], [150, -100]], hold: 600, brush: { kind: 'air', color: '#fff6e0', opacity: 0.3, maxWidth: 18, softness: 1, flowRate: 30 } },
      { ...wing, id: `eye-${s}`, path: [[96, 78], [99, 80]], hold: 500, brush: { kind: 'air', color: '#3b1f6b', opacity: 0.3, maxWidth: 16, softness: 1, flowRate: 30 } },
    );
  }
  list.push(
    { id: 'body', side: 1, path: [[0, -30], [0, 20], [0, 80]], brush: { kind: 'paint', color: '#2a1810', opacity: 1, maxWidth: 12, softness: 0.2 } },
    { id: 'antenna-left', side: -1, path: [[2, -32], [14, -70], [30, -92]], brush: { kind: 'solid', color: '#2a1810', opacity: 1, maxWidth: 2.5 } },
    { id: 'antenna-right', side: 1, path: [[2, -32], [14, -70], [30, -92]], brush: { kind: 'solid', color: '#2a1810', opacity: 1, maxWidth: 2.5 } },
  );
  return list;
}

/// Paints one curve alone in an empty sketch layer (seen with the wings at `angle`) and returns
/// the saved stroke.
function paint(c, angle) {
  core.newProject();
  const b = mergeBrush(DEFAULT_BRUSH, { pressure: false, stabiliser: 0, spacing: 0.25, jitter: 0, ...c.brush, minWidth: c.brush.maxWidth });
  applyBrush(core, b);
  const pts = samples(c.path, 0.8).map(([x, y, p]) => [...place([x, y], c.side, angle), p]);
  const q = new RecordQueue();
  let t = 0;
  pts.forEach(([x, y, , p], i) => q.push(i ? Phase.Move : Phase.Down, 1, 0, x, y, p, 0, 0, (t += 8)));
  const [x, y, , p] = pts.at(-1);
  for (let held = 0; held < (c.hold ?? 0); held += 8) q.push(Phase.Move, 1, 0, x, y, p, 0, 0, (t += 8));
  q.push(Phase.Up, 1, 0, x, y, p, 0, 0, (t += 8));
  const { data, count } = q.take();
  core.pointer(data, count);
  core.frame();
  const drawn = JSON.parse(core.saveProject()).strokes;
  if (drawn.length !== 1) throw new Error(`${c.id}: painted one curve, got ${drawn.length} strokes`);
  return { ...drawn[0], id: c.id };
}

const wingIds = (side) => curves().filter((c) => c.id.endsWith(`-${side}`) && !c.id.startsWith('antenna')).map((c) => c.id);

/// An extreme: the curves with the wings at `angle`, in painting order (base coats, then glow,
/// edges and spots over them; the body over the wings).
function extreme(id, coords, angle) {
  return { id, coords, curves: curves().map((c) => paint(c, angle)) };
}

const project = {
  format: 'inkbetween', version: 3, name: 'butterfly', paper: [1, 1, 1, 1], nextId: 1000,
  sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [],
  models: [{
    id: 'butterfly', name: 'butterfly', blend: 'linear',
    channels: [
      { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
      { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 },
      { id: 'closed', name: 'wings closed', kind: 'custom', min: 0, max: 100, default: 0 },
    ],
    parts: [
      { id: 'wings-left', name: 'left wings', curves: wingIds('left') },
      { id: 'wings-right', name: 'right wings', curves: wingIds('right') },
      { id: 'body', name: 'body', curves: ['body', 'antenna-left', 'antenna-right'] },
    ],
    extremes: [extreme('open', [0, 0, 0], 0), extreme('folded', [0, 0, 100], FOLDED)],
  }],
  scene: { instances: [], camera: { position: [0, 0, -1000], orientation: [0, 0, 0], zoom: 1 } },
  timeline: { fps: 24, frameCount: 48, tracks: [] },
};

const loaded = core.loadProject(JSON.stringify(project));
if (!loaded.ok) throw new Error(`butterfly: ${loaded.error}`);
const selected = core.selectModel('butterfly');
if (!selected.ok) throw new Error(`butterfly: ${selected.error}`);
const added = core.addInstance('butterfly');
if (!added.ok) throw new Error(`butterfly: instance: ${added.error}`);
const instance = added.value;
// Two flaps: down-stroke quick, up-stroke eased, as a butterfly beats.
for (const [frame, value] of [[0, 0], [12, 100], [24, 0], [36, 100], [47, 0]]) {
  const keyed = core.setKey(instance, 'channel:closed', frame, value, 'ease', 0, 0, 0);
  if (!keyed.ok) throw new Error(`butterfly: key at ${frame}: ${keyed.error}`);
}
const saved = JSON.parse(core.saveProject());
saved.name = 'butterfly';
const out = `${root}public/examples/butterfly.inkbetween.json`;
writeFileSync(out, `${JSON.stringify(saved)}\n`);
const check = core.loadProject(JSON.stringify(saved));
const strokes = saved.models[0].extremes.map((e) => e.curves.length);
console.log(`wrote ${out}: extremes of ${strokes} curves, ${saved.tips?.length ?? 0} tips, loads back: ${check.ok}`);
