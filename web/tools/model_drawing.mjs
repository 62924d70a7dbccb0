// Helpers of the level-1 example generators (make_model_examples, make_head_example,
// make_ball_example, make_airplane_example): views of a 3D shape as an extreme is drawn, curves
// drawn with synthetic pen samples through the wasm core (fitted as a hand-drawn one would be),
// extremes, the project around a model, keys, and writing the example as the studio saves it.
import { writeFileSync } from 'node:fs';

import { Phase, RecordQueue } from '../src/records.js';
import { root } from '../test/support/load_core.mjs';

export const rad = (d) => (d * Math.PI) / 180;

/// Model space (x right, y down, z away from the viewer at rest) to the drawing of a view about
/// `centre` (model px): turned by yaw (Y = 90 shows the model's right side), tipped by pitch
/// (X > 0 seen from above). `project` gives [x, y, z] (z for depth and facing).
export function view(yaw, pitch, centre) {
  const cy = Math.cos(rad(yaw)), sy = Math.sin(rad(yaw)), cp = Math.cos(rad(pitch)), sp = Math.sin(rad(pitch));
  const turn = ([x, y, z]) => {
    const x1 = x * cy - z * sy, z1 = x * sy + z * cy;
    return [x1, y * cp - z1 * sp, y * sp + z1 * cp];
  };
  return { turn, project: (p) => { const [x, y, z] = turn(p); return [centre[0] + x, centre[1] + y, z]; } };
}

/// True when a surface of outward normal `n` faces the viewer in `v` by more than `by`.
export const facing = (v, n, by = 0.05) => { const t = v.turn(n); return -t[2] / Math.hypot(...t) > by; };

/// Pen samples every ~`spacing` px along a polyline (3 by default; a larger spacing is kept to
/// at least 24 samples a curve), pressure swelling in the middle.
function resample(points, closed, spacing = 3) {
  const pts = closed ? [...points, points[0]] : points;
  let length = 0;
  for (let i = 0; i + 1 < pts.length; i++) length += Math.hypot(pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1]);
  const step = spacing > 3 ? Math.max(3, Math.min(spacing, length / 24)) : spacing;
  const out = [];
  for (let i = 0; i + 1 < pts.length; i++) {
    const [a, b] = [pts[i], pts[i + 1]];
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / step));
    for (let k = 0; k < n; k++) out.push([a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n]);
  }
  out.push(pts.at(-1));
  return out.map(([x, y], i) => [x, y, 0.55 + 0.3 * Math.sin((Math.PI * i) / Math.max(1, out.length - 1))]);
}

const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);

/// Draws each of `curves` ([{id, points, closed, colour, fill, fillAlpha, width}]) alone in an empty sketch
/// layer (so edges that coincide in this view are not taken for oversketches) and returns the
/// saved stroke objects in the same order. With `pan`, the paper is panned by it first, so that
/// points around the paper's origin (negative ones too) are drawn on the screen; `spacing`: px
/// between pen samples (a sparser pen keeps a file of many extremes small).
export function drawStrokes(core, curves, pan = [0, 0], spacing = 3) {
  return curves.map((c) => {
    core.newProject();
    if (pan[0] || pan[1]) core.setView(pan[0], pan[1], 1, 0);
    core.setBrushColor(...rgb(c.colour), 1);
    core.setWidthRange(c.width * 0.5, c.width);
    core.setFill(Boolean(c.fill), ...(c.fill ? rgb(c.fill) : [1, 1, 1]), c.fillAlpha ?? 1);
    core.setStabiliser(0);
    const q = new RecordQueue();
    const samples = resample(c.points.map(([x, y]) => [x + pan[0], y + pan[1]]), c.closed, spacing);
    samples.forEach(([x, y, p], i) => q.push(i ? Phase.Move : Phase.Down, 1, 0, x, y, p, 0, 0, i * 4));
    const [x, y, p] = samples.at(-1);
    q.push(Phase.Up, 1, 0, x, y, p, 0, 0, samples.length * 4);
    const { data, count } = q.take();
    core.pointer(data, count);
    core.frame();
    let drawn = JSON.parse(core.saveProject()).strokes;
    if (drawn.length !== 1) throw new Error(`${c.id}: drew one curve, got ${drawn.length} strokes`);
    // A loop that starts at a corner may end open, as a hand-drawn one can: closed as L does.
    if (c.closed && !drawn[0].closed) {
      core.selectAll();
      core.toggleClosed();
      drawn = JSON.parse(core.saveProject()).strokes;
    }
    return drawn[0];
  });
}

/// One extreme: every curve drawn as seen at `coords`, back to front by descending `depth`;
/// curves with `visible: false` are kept (parked where they go behind) but hidden.
export function extreme(core, id, coords, curves, pan) {
  const strokes = drawStrokes(core, curves, pan);
  const entries = curves.map((c, i) => ({ c, s: { ...strokes[i], id: c.id, ...(c.visible === false ? { visible: false } : {}) } }));
  entries.sort((a, b) => b.c.depth - a.c.depth);
  return { id, coords, curves: entries.map((e) => e.s) };
}

export const CHANNELS = [
  { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
  { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 },
];

/// A project (format 2, which the core migrates on load) holding `models`, an empty scene and a
/// timeline of `frameCount` frames at 24 fps.
export function modelProject(name, models, frameCount = 72) {
  return {
    format: 'inkbetween', version: 2, name, paper: [1, 1, 1, 1], nextId: 1000,
    sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [], models,
    scene: { instances: [], camera: { position: [0, 0, -1000], orientation: [0, 0, 0], zoom: 1 } },
    timeline: { fps: 24, frameCount, tracks: [] },
  };
}

/// Keys [[frame, value, interpolation = 'ease', tension, continuity, bias]] on one property.
export function keys(core, object, property, frames) {
  for (const [frame, value, interpolation = 'ease', t = 0, c = 0, b = 0] of frames) {
    if (!core.setKey(object, property, frame, value, interpolation, t, c, b).ok) throw new Error(core.lastError?.() ?? `${object}.${property} @${frame}`);
  }
}

/// Opens `project` in the core and adds an instance of each of `instanceOf` (model ids, default
/// the first model); returns the instance ids.
export function open(core, project, instanceOf = [project.models[0].id]) {
  const r = core.loadProject(JSON.stringify(project));
  if (!r.ok) throw new Error(`${project.name}: ${r.error}`);
  return instanceOf.map((m) => {
    const added = core.addInstance(m);
    if (!added.ok) throw new Error(`${project.name}: instance of ${m}: ${added.error}`);
    return added.value;
  });
}

/// Writes the open project as public/examples/NAME.inkbetween.json, exactly as the studio saves
/// it, after checking that it loads back and saves unchanged.
export function write(core, name, extra = '') {
  const project = JSON.parse(core.saveProject());
  project.name = name;
  const text = JSON.stringify(project);
  const loaded = core.loadProject(text);
  if (!loaded.ok) throw new Error(`${name}: ${loaded.error}`);
  const saved = core.saveProject();
  const out = `${root}public/examples/${name}.inkbetween.json`;
  writeFileSync(out, `${saved}\n`);
  const again = core.loadProject(saved);
  console.log(`wrote ${out}: ${saved.length} bytes, ${project.models.map((m) => `${m.name}: ${m.extremes.length} extremes`).join(', ')}, ` +
    `loads back: ${again.ok}, save -> load -> save unchanged: ${core.saveProject() === saved} ${extra}`);
}

/// The path of a face as a polygon: one straight cubic per edge, starting at its first corner.
/// The fitter rounds a corner it turns by less than its corner angle (the wall meeting the roof's
/// slope) into a segment of its own, and a face parked edge-on collapses into an out-and-back
/// line; the in-between matches curves of different segment counts by position along them, so
/// a corner of one extreme met a point along an edge of another (bevelled corners, the roof's
/// ridge opening). So every face keeps the same corners, in the same order, in every extreme (a
/// parked face's corners are its projected quad collapsed: some of its edges have no length);
/// widths follow the pen's pressure swell along the control points, the same in every extreme.
export function polygonPath(stroke, points) {
  const n = points.length, out = [], widths = [];
  const { minWidth, maxWidth } = stroke.style.pressure;
  for (let k = 0; k <= n; k++) {
    const [a, b] = [points[k % n], points[(k + 1) % n]];
    out.push(a[0], a[1]);
    if (k < n) for (const t of [1 / 3, 2 / 3]) out.push(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t);
  }
  const count = out.length / 2;
  for (let i = 0; i < count; i++) widths.push(minWidth + (maxWidth - minWidth) * (0.55 + 0.3 * Math.sin((Math.PI * i) / (count - 1))));
  const round = (v) => Math.round(v * 1000) / 1000;
  return { points: out.map(round), widths: widths.map(round), alphas: widths.map(() => 1) };
}
