// The tree repository of the examples (make_tree_examples.mjs), drawn as an animator would draw
// it (dissertation 8.3.2): branches upright, foot at the bottom, each view two slightly
// irregular side lines, a bark-coloured body under them and a bark mark that travels round the
// branch as it turns; foliage as scalloped closed clouds, different in every view. Views over
// Y rotation 0/90/180/270 and X rotation -90/0/90, every curve drawn with synthetic pen samples
// through the wasm core (model_drawing.mjs), so they are fitted as hand-drawn ones are.
import { CHANNELS, extreme, rad } from './model_drawing.mjs';

export const YAWS = [0, 90, 180, 270];
export const PITCHES = [-90, 0, 90];
const PAN = [500, 400];  // where the model's origin (a branch's foot) is on the screen while drawing

/// A small repeatable wobble for view (yaw, pitch) and variant `v`: the hand never draws the
/// same line twice.
function wobble(yaw, pitch, v, k) {
  const s = Math.sin(yaw * 12.9898 + pitch * 78.233 + v * 37.719 + k * 4.1414) * 43758.5453;
  return s - Math.floor(s);  // 0..1
}

/// One side line from the foot (t = 0) to the top (t = 1), x on side `sign` (-1 left, +1 right).
function side(sign, { height, foot, top, bend, wave, phase, flare }) {
  const pts = [];
  for (let i = 0; i <= 12; i++) {
    const t = i / 12;
    const half = foot + (top - foot) * t + flare * (1 - t) ** 3;
    const x = sign * half + bend * Math.sin(Math.PI * t) + wave * Math.sin(2.6 * Math.PI * t + phase);
    pts.push([x, -height * t]);
  }
  return pts;
}

/// The curves of a branch seen at (yaw, pitch), variant `v` (0 straighter, 1 more crooked).
function branchCurves(yaw, pitch, v, ink) {
  const r = (k) => wobble(yaw, pitch, v, k);
  const endOn = Math.abs(pitch) === 90;  // seen along its axis: drawn upright, stubbier
  const shape = {
    height: endOn ? 104 : 120, foot: endOn ? 17 : 14, top: endOn ? 12 : 9,
    bend: (v ? 6 : 2.5) * (r(1) - 0.5) * 2, wave: (v ? 2.2 : 1.2) * (0.6 + r(2)), phase: 6.28 * r(3), flare: v ? 6 : 4,
  };
  const left = side(-1, { ...shape, phase: shape.phase });
  const right = side(1, { ...shape, phase: shape.phase + 1.3 + r(4) });
  const body = [...left, ...[...right].reverse()];
  // The bark mark sits on the side facing the viewer, moving across the branch as it turns.
  const across = Math.sin(rad(yaw + 30 * v)) * (endOn ? 0.2 : 0.55);
  const mark = Array.from({ length: 6 }, (_, i) => {
    const t = 0.35 + 0.05 * v + i * 0.045;
    const half = shape.foot + (shape.top - shape.foot) * t;
    return [across * half + 2.5 * Math.sin(i * 1.1 + r(5) * 3), -shape.height * t];
  });
  return [
    { id: 'body', points: body, closed: true, colour: ink.body, fill: ink.body, width: 1, depth: 2 },
    { id: 'side-left', points: left, closed: false, colour: ink.line, width: 2.6, depth: 1 },
    { id: 'side-right', points: right, closed: false, colour: ink.line, width: 2.6, depth: 1 },
    { id: 'bark', points: mark, closed: false, colour: ink.line, width: 1.6, depth: 0 },
  ];
}

/// A scalloped cloud standing on the origin (its foot at the branch's base), seen at (yaw, pitch).
function foliageCurves(yaw, pitch, v, ink) {
  const r = (k) => wobble(yaw, pitch, v + 7, k);
  const R = 58 + 6 * r(1), lobes = 7 + Math.floor(3 * r(2)), phase = 6.28 * r(3);
  const squash = Math.abs(pitch) === 90 ? 1.12 : 0.92 + 0.1 * r(4);  // from above or below: rounder and wider
  const points = [];
  for (let i = 0; i < 120; i++) {
    const a = Math.PI / 2 + (2 * Math.PI * i) / 120;  // from the bottom, round
    const lobe = Math.abs(Math.sin((lobes * a) / 2 + phase));
    const rr = R * (0.86 + 0.16 * lobe ** 0.6);
    points.push([squash * rr * Math.cos(a), -R * 1.05 + rr * Math.sin(a)]);
  }
  return [{ id: 'cloud', points, closed: true, colour: ink.line, fill: ink.fill, width: 6, depth: 0 }];  // a bold outline: clouds are drawn small
}

/// A model of every view of `curvesAt(yaw, pitch)` (its curve ids prefixed by the model's: a
/// curve belongs to one model).
function viewsModel(core, id, name, curvesAt) {
  const extremes = [];
  for (const pitch of PITCHES) {
    for (const yaw of YAWS) {
      const curves = curvesAt(yaw, pitch).map((c) => ({ ...c, id: `${id}-${c.id}` }));
      extremes.push(extreme(core, `${id}-y${yaw}-x${pitch}`, [yaw, pitch], curves, PAN));
    }
  }
  return { id, name, blend: 'linear', channels: CHANNELS, extremes, parts: [] };
}

const BARK = { line: '#3a2717', body: '#8c6443' };

/// The repository's models: two branches and, when `leafy`, two foliage clouds (a lighter and
/// a darker green). Returns [{model, role}] in the order the repository lists them.
export function repository(core, { leafy = true } = {}) {
  const out = [
    { model: viewsModel(core, 'branch-straight', 'branch (straight)', (y, p) => branchCurves(y, p, 0, BARK)), role: 'branch' },
    { model: viewsModel(core, 'branch-crooked', 'branch (crooked)', (y, p) => branchCurves(y, p, 1, BARK)), role: 'branch' },
  ];
  if (leafy) {
    out.push({ model: viewsModel(core, 'leaves-light', 'leaves (light)', (y, p) => foliageCurves(y, p, 0, { line: '#2f5526', fill: '#79b257' })), role: 'foliage' });
    out.push({ model: viewsModel(core, 'leaves-dark', 'leaves (dark)', (y, p) => foliageCurves(y, p, 1, { line: '#254620', fill: '#5c9944' })), role: 'foliage' });
  }
  return out;
}
