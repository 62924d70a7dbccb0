// Regenerates the 2.5D examples in public/examples/ through the wasm core (after building the
// app module): `node web/tools/make_model_examples.mjs`.
// - house: a gabled house with four extremes at (Y, X) = (0, 0), (0, 45), (30, 0), (30, 45)
//   and a camera orbiting from one corner of that grid to the next.
// (The head, the ball and the airplane have generators of their own: make_head_example.mjs,
// make_ball_example.mjs, make_airplane_example.mjs.)
// Each extreme is drawn with synthetic pen strokes (so its curves are fitted by the core, as a
// hand-drawn one would be) along the outlines of a simple 3D shape seen from that angle; the
// curves get the same ids in every extreme, visibility and drawing order from the 3D facing
// and depth. Scene and keys are set through the App's calls.
import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from '../test/support/load_core.mjs';
import { polygonPath, write } from './model_drawing.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);
const CENTRE = [500, 330];
const rad = (d) => (d * Math.PI) / 180;

/// Model space (x right, y down, z away from the viewer at rest) to the drawing of a view:
/// turned by yaw (Y = 90 shows the model's right side), tipped by pitch (X > 0 seen from above).
function view(yaw, pitch) {
  const cy = Math.cos(rad(yaw)), sy = Math.sin(rad(yaw)), cp = Math.cos(rad(pitch)), sp = Math.sin(rad(pitch));
  const turn = ([x, y, z]) => {
    const x1 = x * cy - z * sy, z1 = x * sy + z * cy;
    return [x1, y * cp - z1 * sp, y * sp + z1 * cp];
  };
  return { turn, project: (p) => { const [x, y, z] = turn(p); return [CENTRE[0] + x, CENTRE[1] + y, z]; } };
}

/// Pen samples every ~3 px along a polyline, pressure swelling in the middle.
function resample(points, closed) {
  const pts = closed ? [...points, points[0]] : points;
  const out = [];
  for (let i = 0; i + 1 < pts.length; i++) {
    const [a, b] = [pts[i], pts[i + 1]];
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / 3));
    for (let k = 0; k < n; k++) out.push([a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n]);
  }
  out.push(pts.at(-1));
  return out.map(([x, y], i) => [x, y, 0.55 + 0.3 * Math.sin((Math.PI * i) / Math.max(1, out.length - 1))]);
}

/// Draws each of `curves` ([{points, closed, colour, fill, width}]) alone in an empty sketch
/// layer (so edges that coincide in this view are not taken for oversketches) and returns the
/// saved stroke objects in the same order.
function drawStrokes(curves) {
  const strokes = [];
  for (const c of curves) {
    core.newProject();
    const [r, g, b] = [1, 3, 5].map((i) => parseInt(c.colour.slice(i, i + 2), 16) / 255);
    core.setBrushColor(r, g, b, 1);
    core.setWidthRange(c.width * 0.5, c.width);
    const fill = c.fill ? [1, 3, 5].map((i) => parseInt(c.fill.slice(i, i + 2), 16) / 255) : [1, 1, 1];
    core.setFill(Boolean(c.fill), ...fill, 1);
    core.setStabiliser(0);
    const q = new RecordQueue();
    const samples = resample(c.points, c.closed);
    samples.forEach(([x, y, p], i) => q.push(i ? Phase.Move : Phase.Down, 1, 0, x, y, p, 0, 0, i * 4));
    const [x, y, p] = samples.at(-1);
    q.push(Phase.Up, 1, 0, x, y, p, 0, 0, samples.length * 4);
    const { data, count } = q.take();
    core.pointer(data, count);
    core.frame();
    const drawn = JSON.parse(core.saveProject()).strokes;
    if (drawn.length !== 1) throw new Error(`${c.id}: drew one curve, got ${drawn.length} strokes`);
    strokes.push(drawn[0]);
  }
  return strokes;
}

/// One extreme: every curve drawn as seen at `coords`, ordered back to front by `order`.
function extreme(id, coords, curves, sortKey) {
  const strokes = drawStrokes(curves).map((s, i) => ({ ...s, closed: true, path: polygonPath(s, curves[i].points) }));
  const entries = curves.map((c, i) => ({ c, s: { ...strokes[i], id: c.id, ...(c.visible ? {} : { visible: false }) } }));
  entries.sort((a, b) => sortKey(b.c) - sortKey(a.c));
  return { id, coords, curves: entries.map((e) => e.s) };
}

function modelProject(name, model) {
  return {
    format: 'inkbetween', version: 2, name, paper: [1, 1, 1, 1], nextId: 1000,
    sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [], models: [model],
    scene: { instances: [], camera: { position: [0, 0, -1000], orientation: [0, 0, 0], zoom: 1 } },
    timeline: { fps: 24, frameCount: 72, tracks: [] },
  };
}

const CHANNELS = [
  { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
  { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 },
];

// ---- The house ----
const W = 120, H = 75, D = 90, RIDGE = -165;
const houseFaces = [
  { id: 'front-wall', part: 'front', pts: [[-W, H, -D], [W, H, -D], [W, -H, -D], [0, RIDGE, -D], [-W, -H, -D]], fill: '#f3e3c3' },
  { id: 'door', part: 'front', detail: true, pts: [[-28, H, -D], [-28, 5, -D], [28, 5, -D], [28, H, -D]], fill: '#9c5b3b' },
  { id: 'front-window', part: 'front', detail: true, pts: [[52, -45, -D], [95, -45, -D], [95, -8, -D], [52, -8, -D]], fill: '#bcd8ef' },
  { id: 'side-wall', part: 'side', pts: [[-W, H, -D], [-W, H, D], [-W, -H, D], [-W, -H, -D]], fill: '#e6d0a8' },
  { id: 'side-window', part: 'side', detail: true, pts: [[-W, -42, -45], [-W, -42, 15], [-W, 0, 15], [-W, 0, -45]], fill: '#bcd8ef' },
  { id: 'roof-left', part: 'roof', pts: [[-W - 12, -H + 8, -D - 12], [0, RIDGE - 4, -D - 12], [0, RIDGE - 4, D + 12], [-W - 12, -H + 8, D + 12]], fill: '#b5493a' },
  { id: 'roof-right', part: 'roof', pts: [[W + 12, -H + 8, -D - 12], [0, RIDGE - 4, -D - 12], [0, RIDGE - 4, D + 12], [W + 12, -H + 8, D + 12]], fill: '#a8402f' },
];

/// Outward normal of a planar face (the house's centre is inside).
function outwardNormal(pts) {
  const [a, b, c] = pts;
  const u = b.map((v, i) => v - a[i]), w = c.map((v, i) => v - a[i]);
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  const centroid = [0, 1, 2].map((k) => pts.reduce((s, p) => s + p[k], 0) / pts.length);
  const inside = [0, -20, 0];
  const out = centroid.map((v, i) => v - inside[i]);
  const sign = n.reduce((s, v, i) => s + v * out[i], 0) < 0 ? -1 : 1;
  return n.map((v) => v * sign);
}
for (const f of houseFaces) f.normal = outwardNormal(f.pts);

function houseCurves(yaw, pitch) {
  const v = view(yaw, pitch);
  const curves = houseFaces.map((f) => {
    const n = v.turn(f.normal);
    const facing = -n[2] / Math.hypot(...n);
    const projected = f.pts.map(v.project);
    const depth = projected.reduce((s, p) => s + p[2], 0) / projected.length;
    return { id: f.id, part: f.part, detail: f.detail, points: projected, closed: true, colour: '#2a2522', fill: f.fill,
      width: f.detail ? 2.5 : 3.5, visible: facing > 0.08, depth };
  });
  // A door or window is drawn just in front of its own wall (filled shapes do not cut holes: one
  // sorted behind its wall by its own centre's depth would be hidden under it).
  for (const c of curves) if (c.detail) c.depth = curves.find((w) => w.part === c.part && !w.detail).depth - 1;
  return curves;
}

function house() {
  const coords = [[0, 0], [0, 45], [30, 0], [30, 45]];
  const extremes = coords.map((c, i) => extreme(`e${i + 1}`, c, houseCurves(...c), (x) => x.depth));
  const parts = ['front', 'side', 'roof'].map((p) => ({ id: p, name: p, curves: houseFaces.filter((f) => f.part === p).map((f) => f.id) }));
  return modelProject('house', { id: 'house', name: 'house', blend: 'linear', channels: CHANNELS, parts, extremes });
}

function keys(object, property, frames) {
  for (const [frame, value, interpolation = 'ease'] of frames) {
    if (!core.setKey(object, property, frame, value, interpolation, 0, 0, 0)) throw new Error(core.lastError());
  }
}

function open(project) {
  const r = core.loadProject(JSON.stringify(project));
  if (!r.ok) throw new Error(`${project.name}: ${r.error}`);
  if (!core.selectModel(project.models[0].id)) throw new Error(core.lastError());
  return core.addInstance(project.models[0].id);
}

// The house: the camera orbits its centre through the four corners of the extremes' grid.
// Camera yaw and pitch are the opposite of the views' angles (turning the camera one way shows
// the house turned the other); the camera position keeps it 1000 px from the house, looking at it.
{
  open(house());
  const corners = [[0, 0], [30, 0], [30, 45], [0, 45], [0, 0]];
  const frames = [0, 18, 36, 54, 71];
  const track = { yaw: [], pitch: [], 'position.x': [], 'position.y': [], 'position.z': [] };
  for (let k = 0; k + 1 < corners.length; k++) {
    for (let s = 0; s < 6; s++) {
      const t = s / 6, e = t * t * (3 - 2 * t);
      const f = Math.round(frames[k] + (frames[k + 1] - frames[k]) * t);
      const yaw = -(corners[k][0] + (corners[k + 1][0] - corners[k][0]) * e);
      const pitch = corners[k][1] + (corners[k + 1][1] - corners[k][1]) * e;
      // Looking along R(yaw, pitch) * +z from 1000 px before the house.
      const fwd = [Math.cos(rad(pitch)) * Math.sin(rad(yaw)), -Math.sin(rad(pitch)), Math.cos(rad(pitch)) * Math.cos(rad(yaw))];
      track.yaw.push([f, yaw, 'linear']);
      track.pitch.push([f, -pitch, 'linear']);
      ['position.x', 'position.y', 'position.z'].forEach((p, i) => track[p].push([f, -1000 * fwd[i] * (i === 1 ? -1 : 1), 'linear']));
    }
  }
  for (const [property, list] of Object.entries(track)) keys('camera', property, [...list, [71, list[0][1], 'linear']]);
  write(core, 'house', '(camera orbit)');
}
