// Drawing helpers of make_rig_examples.mjs: rotations in the scene's senses, the views an extreme
// of a bound part is drawn in, silhouettes of simple solids, and curves drawn with synthetic pen
// samples through the wasm core (so they are fitted as hand-drawn ones would be).
import { Phase, RecordQueue } from '../src/records.js';

const rad = (d) => (d * Math.PI) / 180;

// rotateY takes +z towards +x, rotateX +y towards +z, rotateZ +x towards +y (core/anim/rotation.hpp).
export const rotY = (a) => ([x, y, z]) => [x * Math.cos(rad(a)) + z * Math.sin(rad(a)), y, -x * Math.sin(rad(a)) + z * Math.cos(rad(a))];
export const rotX = (a) => ([x, y, z]) => [x, y * Math.cos(rad(a)) - z * Math.sin(rad(a)), y * Math.sin(rad(a)) + z * Math.cos(rad(a))];

/// A bone's rest rotation about the view axis as the file's quaternion [w, x, y, z].
export const rollQuat = (deg) => [Math.cos(rad(deg) / 2), 0, 0, Math.sin(rad(deg) / 2)];

/// How a part is drawn at channel coords (yaw, pitch): turned about its bone's head as the
/// camera that sees it at those angles upright does (pitch after yaw, as viewAngles reads
/// them), projected along z. Returns [x, y, z] (z for facing tests).
export function viewAt(yaw, pitch, head) {
  const turn = (p) => rotX(pitch)(rotY(yaw)(p));
  return {
    turn,
    project: (p) => {
      const [x, y, z] = turn(p.map((v, i) => v - head[i]));
      return [head[0] + x, head[1] + y, head[2] + z];
    },
  };
}

/// True when a surface with outward normal `n` (model axes at rest) faces the viewer.
export const faces = (view, n) => view.turn(n)[2] < -0.05;

/// Outline of a stadium (the silhouette of a capsule seen along z) from a to b, radius r.
export function stadium(a, b, r, n = 10) {
  const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy);
  const ang = len > 1e-6 ? Math.atan2(dy, dx) : -Math.PI / 2;
  const out = [];
  for (const [c, from] of [[b, ang - Math.PI / 2], [a, ang + Math.PI / 2]]) {
    for (let i = 0; i <= n; i++) {
      const t = from + (Math.PI * i) / n;
      out.push([c[0] + r * Math.cos(t), c[1] + r * Math.sin(t)]);
    }
  }
  return out;
}

/// Convex hull of 2D points (monotone chain), counter-clockwise on screen.
export function hull(points) {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list) => {
    const h = [];
    for (const q of list) {
      while (h.length >= 2 && cross(h.at(-2), h.at(-1), q) <= 0) h.pop();
      h.push(q);
    }
    return h.slice(0, -1);
  };
  return [...half(p), ...half([...p].reverse())];
}

/// An ellipse in 3D: centre c, half-axes u and v.
export const ellipse3d = (c, u, v, n = 20) => Array.from({ length: n }, (_, i) => {
  const t = (2 * Math.PI * i) / n;
  return c.map((x, k) => x + u[k] * Math.cos(t) + v[k] * Math.sin(t));
});

/// Pen samples every ~`step` px along a polyline, pressure swelling in the middle.
function resample(points, closed, step) {
  const pts = closed ? [...points, points[0]] : points;
  const out = [];
  for (let i = 0; i + 1 < pts.length; i++) {
    const [a, b] = [pts[i], pts[i + 1]];
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / step));
    for (let k = 0; k < n; k++) out.push([a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n]);
  }
  out.push(pts.at(-1));
  return out.map(([x, y], i) => [x, y, 0.6 + 0.3 * Math.sin((Math.PI * i) / Math.max(1, out.length - 1))]);
}

const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);

/// Draws `c` ({id, points, closed, colour, fill, width}) alone in an empty sketch layer and
/// returns the saved stroke with the curve's id.
export function drawCurve(core, c) {
  core.newProject();
  core.setBrushColor(...rgb(c.colour), 1);
  core.setWidthRange(c.width * 0.6, c.width);
  core.setFill(Boolean(c.fill), ...(c.fill ? rgb(c.fill) : [1, 1, 1]), 1);
  core.setStabiliser(0);
  const q = new RecordQueue();
  const samples = resample(c.points.map((p) => [p[0], p[1]]), c.closed, 6);
  samples.forEach(([x, y, p], i) => q.push(i ? Phase.Move : Phase.Down, 1, 0, x, y, p, 0, 0, i * 6));
  const [x, y, p] = samples.at(-1);
  q.push(Phase.Up, 1, 0, x, y, p, 0, 0, samples.length * 6);
  const { data, count } = q.take();
  core.pointer(data, count);
  core.frame();
  const drawn = JSON.parse(core.saveProject()).strokes;
  if (drawn.length !== 1) throw new Error(`${c.id}: drew one curve, got ${drawn.length} strokes`);
  return { ...drawn[0], id: c.id, ...(c.visible === false ? { visible: false } : {}) };
}
