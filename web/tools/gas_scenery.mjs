// The scenery of the gas examples, drawn in picture px of the camera's 1280 x 720 field (the
// instances stand at the scene's origin, where a model px is a picture px): a cottage with a
// chimney seen from four sides (fig. 9.4), a kettle barbecue (figs. 9.5-9.6), a garden hose on
// the lawn (fig. 9.7) and the word CARTOON (fig. 9.8). Flat faces are drawn as polygons with
// the same corners in every view (the in-between matches curves by position along them), the
// rest with synthetic pen samples as model_drawing.mjs draws every curve.
import { drawStrokes, extreme, polygonPath, view } from './model_drawing.mjs';
import { componentModel } from './gas_components.mjs';

const LINE = '#2a2522';

/// An extreme of flat faces ([{id, points, fill, width, visible, depth}]) back to front.
function facesExtreme(core, id, coords, faces) {
  const strokes = drawStrokes(core, faces.map((f) => ({ ...f, closed: true, colour: f.colour ?? LINE })));
  const entries = faces.map((f, i) => ({ f, s: { ...strokes[i], id: f.id, closed: true, path: polygonPath(strokes[i], f.points),
    ...(f.visible === false ? { visible: false } : {}) } }));
  entries.sort((a, b) => b.f.depth - a.f.depth);
  return { id, coords, curves: entries.map((e) => e.s) };
}

// ---- The cottage (fig. 9.4) ----
export const HOUSE_CENTRE = [560, 560];  // picture px of the house's middle at ground level's height
const W = 130, H = 80, D = 95, RIDGE = -175;
const CH = { x: 62, z: 30, w: 17, top: -208 };  // the chimney on the right slope, behind the ridge
const roofY = (x) => RIDGE + ((-H + 8 - RIDGE) * Math.abs(x)) / (W + 12);  // the slope's height at x
const box = (x0, x1, y0, y1, z0, z1) => ({ x0, x1, y0, y1, z0, z1 });
const chimney = box(CH.x - CH.w, CH.x + CH.w, CH.top, roofY(CH.x - CH.w) + 6, CH.z - CH.w, CH.z + CH.w);
const HOUSE_FACES = [
  { id: 'front-wall', pts: [[-W, H, -D], [W, H, -D], [W, -H, -D], [0, RIDGE, -D], [-W, -H, -D]], fill: '#f3e3c3' },
  { id: 'back-wall', pts: [[W, H, D], [-W, H, D], [-W, -H, D], [0, RIDGE, D], [W, -H, D]], fill: '#eadbb9' },
  { id: 'door', on: 'front-wall', pts: [[-30, H, -D], [-30, 8, -D], [30, 8, -D], [30, H, -D]], fill: '#9c5b3b' },
  { id: 'front-window', on: 'front-wall', pts: [[56, -45, -D], [100, -45, -D], [100, -8, -D], [56, -8, -D]], fill: '#bcd8ef' },
  { id: 'back-window', on: 'back-wall', pts: [[-30, -40, D], [30, -40, D], [30, 0, D], [-30, 0, D]], fill: '#bcd8ef' },
  { id: 'left-wall', pts: [[-W, H, D], [-W, H, -D], [-W, -H, -D], [-W, -H, D]], fill: '#e6d0a8' },
  { id: 'left-window', on: 'left-wall', pts: [[-W, -42, 15], [-W, -42, -45], [-W, 0, -45], [-W, 0, 15]], fill: '#bcd8ef' },
  { id: 'right-wall', pts: [[W, H, -D], [W, H, D], [W, -H, D], [W, -H, -D]], fill: '#e6d0a8' },
  { id: 'roof-left', pts: [[-W - 12, -H + 8, -D - 12], [0, RIDGE - 4, -D - 12], [0, RIDGE - 4, D + 12], [-W - 12, -H + 8, D + 12]], fill: '#b5493a' },
  { id: 'roof-right', pts: [[W + 12, -H + 8, D + 12], [0, RIDGE - 4, D + 12], [0, RIDGE - 4, -D - 12], [W + 12, -H + 8, -D - 12]], fill: '#a8402f' },
  { id: 'chimney-front', pts: [[chimney.x0, chimney.y1, chimney.z0], [chimney.x1, chimney.y1, chimney.z0], [chimney.x1, chimney.y0, chimney.z0], [chimney.x0, chimney.y0, chimney.z0]], fill: '#9a5a45' },
  { id: 'chimney-back', pts: [[chimney.x1, chimney.y1, chimney.z1], [chimney.x0, chimney.y1, chimney.z1], [chimney.x0, chimney.y0, chimney.z1], [chimney.x1, chimney.y0, chimney.z1]], fill: '#8a4d3b' },
  { id: 'chimney-left', pts: [[chimney.x0, chimney.y1, chimney.z1], [chimney.x0, chimney.y1, chimney.z0], [chimney.x0, chimney.y0, chimney.z0], [chimney.x0, chimney.y0, chimney.z1]], fill: '#86493a' },
  { id: 'chimney-right', pts: [[chimney.x1, chimney.y1, chimney.z0], [chimney.x1, chimney.y1, chimney.z1], [chimney.x1, chimney.y0, chimney.z1], [chimney.x1, chimney.y0, chimney.z0]], fill: '#86493a' },
];
/// The chimney's mouth (model space): where the smoke comes out.
export const CHIMNEY_TOP = [CH.x, CH.top, CH.z];

/// A face's outward normal: away from the middle of the solid it bounds (the house or the chimney).
function outwardNormal(f) {
  const [a, b, c] = f.pts;
  const u = b.map((v, i) => v - a[i]), w = c.map((v, i) => v - a[i]);
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  const inside = f.id.startsWith('chimney') ? [CH.x, (chimney.y0 + chimney.y1) / 2, CH.z] : [0, -20, 0];
  const centroid = [0, 1, 2].map((k) => f.pts.reduce((s, p) => s + p[k], 0) / f.pts.length);
  const out = centroid.map((v, i) => v - inside[i]);
  return n.reduce((s, v, i) => s + v * out[i], 0) < 0 ? n.map((v) => -v) : n;
}

/// The cottage's faces seen at `yaw`: visible where they face the viewer, sorted by depth, a
/// window just in front of its wall.
function houseFaces(yaw) {
  const v = view(yaw, 12, HOUSE_CENTRE);  // seen a little from above, as one sees a cottage
  const faces = HOUSE_FACES.map((f) => {
    const p = f.pts.map(v.project);
    const n = v.turn(outwardNormal(f));
    const facing = -n[2] / Math.hypot(...n);
    const depth = p.reduce((s, q) => s + q[2], 0) / p.length;
    return { id: f.id, on: f.on, points: p.map((q) => [q[0], q[1]]), fill: f.fill, width: f.on ? 2.5 : 3.5, facing, depth };
  });
  for (const f of faces) {
    if (f.on) { const wall = faces.find((w) => w.id === f.on); f.depth = wall.depth - 1; f.facing = wall.facing; }
    f.visible = f.facing > 0.06;
  }
  const lawn = { id: 'lawn', points: Array.from({ length: 40 }, (_, i) => {
    const a = (2 * Math.PI * i) / 40;
    return [HOUSE_CENTRE[0] + 330 * Math.cos(a), HOUSE_CENTRE[1] + 95 + 55 * Math.sin(a)];
  }), fill: '#9cc97a', colour: '#4f7a3a', width: 3, depth: 1e6, visible: true };
  return [lawn, ...faces];
}

/// The cottage seen from the front, the right, behind and the left (its front faces -z).
export function houseModel(core) {
  const yaws = [0, 90, 180, 270];
  const extremes = yaws.map((yaw) => facesExtreme(core, `cottage-y${yaw}`, [yaw, 0], houseFaces(yaw)));
  return { id: 'cottage', name: 'cottage', blend: 'linear', channels: [
    { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
    { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 }], extremes, parts: [] };
}
/// The picture point of model point `p` of the cottage seen at `yaw`.
export const housePoint = (p, yaw) => view(yaw, 12, HOUSE_CENTRE).project(p);

// ---- Single-view scenery: one extreme, drawn strokes ----

/// A model of one extreme at rest of `curves` (picture px).
export function stillModel(core, id, name, curves) {
  return componentModel(core, id, name, [{ yaw: 0, pitch: 0, age: 0 }], () => curves);
}

const ellipseArc = ([cx, cy], [rx, ry], a0, a1, n = 24) => Array.from({ length: n }, (_, i) => {
  const a = a0 + ((a1 - a0) * i) / (n - 1);
  return [cx + rx * Math.cos(a), cy + ry * Math.sin(a)];
});

/// A kettle barbecue on three legs, glowing coals on its grate, two sausages (figs. 9.5-9.6).
export const GRILL = { centre: [640, 470], rx: 150, ry: 34 };
export function barbecueCurves() {
  const { centre: [cx, cy], rx, ry } = GRILL;
  const bowl = [...ellipseArc([cx, cy], [rx, 118], 0, Math.PI, 30)];
  const rim = ellipseArc([cx, cy], [rx, ry], 0, 2 * Math.PI, 40).slice(0, -1);
  const leg = (x0, x1) => [[cx + x0, cy + 80], [cx + x1, cy + 215], [cx + x1 + 8, cy + 215], [cx + x0 + 10, cy + 80]];
  const coals = ellipseArc([cx, cy + 4], [rx - 18, ry - 10], 0, 2 * Math.PI, 40).slice(0, -1);
  const sausage = (x, y, r) => { const c = Math.cos(r), s = Math.sin(r);
    return ellipseArc([0, 0], [34, 9], 0, 2 * Math.PI, 28).slice(0, -1).map(([u, w]) => [x + u * c - w * s, y + u * s + w * c]); };
  return [
    { id: 'ground', points: ellipseArc([cx, cy + 222], [330, 26], 0, 2 * Math.PI, 40).slice(0, -1), closed: true, colour: '#5c7a3a', fill: '#a7c77f', width: 3, depth: 9 },
    { id: 'leg-left', points: leg(-70, -120), closed: true, colour: LINE, fill: '#3a3a3a', width: 2.5, depth: 8 },
    { id: 'leg-right', points: leg(62, 112), closed: true, colour: LINE, fill: '#3a3a3a', width: 2.5, depth: 8 },
    { id: 'leg-back', points: leg(-5, -5), closed: true, colour: LINE, fill: '#2a2a2a', width: 2.5, depth: 8.5 },
    { id: 'bowl', points: bowl, closed: true, colour: LINE, fill: '#2f3b45', width: 4, depth: 7 },
    { id: 'rim', points: rim, closed: true, colour: LINE, fill: '#5a6770', width: 3.5, depth: 6 },
    { id: 'coals', points: coals, closed: true, colour: '#7a1d0a', fill: '#e0502a', width: 2.5, depth: 5 },
    { id: 'sausage-1', points: sausage(cx - 55, cy - 2, 0.12), closed: true, colour: '#4a1e0c', fill: '#b5522b', width: 2.5, depth: 4 },
    { id: 'sausage-2', points: sausage(cx + 45, cy + 5, -0.18), closed: true, colour: '#4a1e0c', fill: '#a8482a', width: 2.5, depth: 4 },
  ];
}

/// A garden hose lying in loops on the lawn, its nozzle held up to the left of the field and
/// spraying up and to the right (fig. 9.7). Returns the curves and the nozzle's mouth.
export const LAWN_Y = 610;  // picture px: where the water lands
export const NOZZLE = { mouth: [268, 452], direction: [0.72, -0.69] };
export function hoseCurves() {
  const [mx, my] = NOZZLE.mouth;
  const hose = [[-10, 650], [90, 668], [190, 652], [240, 612], [225, 570], [196, 548], [200, 522], [mx - 58 * NOZZLE.direction[0], my - 58 * NOZZLE.direction[1]]];
  // The nozzle: a brass barrel along the jet's direction, a darker collar where the hose joins.
  const [dx, dy] = NOZZLE.direction, [nx, ny] = [-dy, dx];
  const quad = (from, to, half) => [[from, -half], [to, -half], [to, half], [from, half]].map(([t, s]) => [mx + dx * t + nx * s, my + dy * t + ny * s]);
  return [
    { id: 'lawn', points: [[0, LAWN_Y - 8], [320, LAWN_Y - 14], [700, LAWN_Y - 6], [1280, LAWN_Y - 12], [1280, 720], [0, 720]], closed: true, colour: '#4f7a3a', fill: '#9cc97a', width: 3, depth: 9 },
    // The hose: a dark edge under a lighter green body, as a rubber tube is inked.
    { id: 'hose-edge', points: hose, closed: false, colour: '#163b1b', width: 17, depth: 6 },
    { id: 'hose', points: hose, closed: false, colour: '#3d9a4a', width: 10, depth: 5 },
    { id: 'collar', points: quad(-58, -40, 10), closed: true, colour: LINE, fill: '#8a5a1c', width: 2.5, depth: 4.5 },
    { id: 'nozzle', points: quad(-42, 0, 7), closed: true, colour: LINE, fill: '#e2b13c', width: 2.5, depth: 4 },
  ];
}

// ---- The word CARTOON (fig. 9.8) ----
/// Block letters 120 px high standing on y = 520, as polygons (picture px); the O's and the A's
/// and R's counters as unfilled loops inside (they cut holes).
export const WORD = { base: 520, height: 130, left: 150, advance: 145 };
function letterShapes(ch, x0) {
  const b = WORD.base, t = b - WORD.height, w = 112, s = 30;  // s: stroke thickness
  const X = (u) => x0 + u, Y = (v) => t + v;
  const ring = (rx, ry, n = 36, [cx, cy] = [x0 + w / 2, (b + t) / 2]) => Array.from({ length: n }, (_, i) => {
    const a = -Math.PI / 2 + (2 * Math.PI * i) / n;
    return [cx + rx * Math.cos(a), cy + ry * Math.sin(a)];
  });
  switch (ch) {
    case 'C': {
      const outer = ellipseArc([x0 + w / 2, (b + t) / 2], [w / 2, WORD.height / 2], -Math.PI * 0.28, -Math.PI * 1.72, 24);
      const inner = ellipseArc([x0 + w / 2, (b + t) / 2], [w / 2 - s, WORD.height / 2 - s], -Math.PI * 1.7, -Math.PI * 0.3, 20);
      return [{ points: [...outer, ...inner] }];
    }
    case 'A':
      return [{ points: [[X(0), b], [X(w / 2 - 16), Y(0)], [X(w / 2 + 16), Y(0)], [X(w), b], [X(w - s), b], [X(w - s - 9), b - 34], [X(s + 9), b - 34], [X(s), b]] },
        { points: [[X(w / 2), Y(34)], [X(w / 2 + 14), b - 60], [X(w / 2 - 14), b - 60]], hole: true }];
    case 'R':
      return [{ points: [[X(0), b], [X(0), Y(0)], [X(70), Y(0)], [X(104), Y(18)], [X(108), Y(48)], [X(84), Y(70)], [X(w), b], [X(w - 34), b], [X(52), Y(76)], [X(s), Y(76)], [X(s), b]] },
        { points: [[X(s), Y(24)], [X(66), Y(24)], [X(78), Y(38)], [X(66), Y(52)], [X(s), Y(52)]], hole: true }];
    case 'T':
      return [{ points: [[X(0), Y(0)], [X(w), Y(0)], [X(w), Y(s)], [X(w / 2 + s / 2), Y(s)], [X(w / 2 + s / 2), b], [X(w / 2 - s / 2), b], [X(w / 2 - s / 2), Y(s)], [X(0), Y(s)]] }];
    case 'O':
      return [{ points: ring(w / 2, WORD.height / 2) }, { points: ring(w / 2 - s, WORD.height / 2 - s, 28), hole: true }];
    case 'N':
      return [{ points: [[X(0), b], [X(0), Y(0)], [X(s), Y(0)], [X(w - s), b - 52], [X(w - s), Y(0)], [X(w), Y(0)], [X(w), b], [X(w - s), b], [X(s), Y(52)], [X(s), b]] }];
    default: throw new Error(`no letter ${ch}`);
  }
}
/// The letters' curves (red lettering with a dark outline; counters cut by unfilled loops).
export function wordCurves(text = 'CARTOON') {
  const curves = [];
  [...text].forEach((ch, i) => letterShapes(ch, WORD.left + i * WORD.advance).forEach((shape, k) => {
    curves.push({ id: `letter-${i}-${k}`, points: shape.points, closed: true, colour: '#2b1a12', fill: shape.hole ? null : '#d8332a', width: 4.5, depth: shape.hole ? 0 : 1 });
  }));
  return curves;
}
