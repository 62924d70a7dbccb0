// The component repository of the gas examples (dissertation 9.3.2, fig. 9.3), drawn as an
// animator would draw it: smoke puffs that grow and fade with age, flames through their life in
// four styles, a drop of water seen from four sides, foam and a speedline. Every component is
// drawn about its origin (the particle's point) pointing "up" (the drawing's -y: the direction
// of travel), each curve with synthetic pen samples through the wasm core (model_drawing.mjs),
// so it is fitted as a hand-drawn one is. A component is a model over yaw, pitch and the
// channel "age" (0..100): the particle's age there picks the in-between.
import { CHANNELS, extreme } from './model_drawing.mjs';

export const AGE = { id: 'age', name: 'Age', kind: 'custom', min: 0, max: 100, default: 0 };
export const GAS_CHANNELS = [...CHANNELS, AGE];
const PAN = [500, 400];  // where the origin is on the screen while drawing

/// A small repeatable wobble (0..1): the hand never draws the same line twice.
export function wobble(...k) {
  const s = Math.sin(k.reduce((a, v, i) => a + v * [12.9898, 78.233, 37.719, 4.1414, 91.7][i % 5], 0)) * 43758.5453;
  return s - Math.floor(s);
}

/// A closed loop of `n` points round the origin, from the top clockwise: radius r(a), squashed.
function loop(r, n = 64, [sx, sy] = [1, 1], [cx, cy] = [0, 0]) {
  return Array.from({ length: n }, (_, i) => {
    const a = -Math.PI / 2 + (2 * Math.PI * i) / n;
    const rr = r(a);
    return [cx + sx * rr * Math.cos(a), cy + sy * rr * Math.sin(a)];
  });
}

/// A scalloped cloud: `lobes` bumps round a circle of radius R.
export function cloud(R, lobes, phase, squash = [1, 1], centre = [0, 0], depth = 0.14) {
  return loop((a) => R * (1 - depth + depth * Math.abs(Math.sin((lobes * a) / 2 + phase)) ** 0.6), 72, squash, centre);
}

/// A flame standing on the origin: a round foot just below it, the body narrowing upward to a
/// licking tip `h` px up; `w` the half width, `lean` px the tip leans right, `lick` how much the
/// sides wave (tongues), `phase` where along the sides they are.
export function flame({ h, w, lean = 0, lick = 0.25, phase = 0, tongues = 1.5 }) {
  const foot = 0.55 * w, n = 22;
  const half = (u) => (u < 0.22 ? Math.sqrt(Math.max(0, 1 - ((0.22 - u) / 0.22) ** 2)) : ((1 - u) / 0.78) ** 0.85) * w;
  const side = (sign) => Array.from({ length: n }, (_, i) => {
    const u = i / (n - 1);  // 0 at the foot, 1 at the tip
    const y = foot - (foot + h) * u;
    const wave = 2 * lick * w * u ** 1.2 * (1 - u) ** 0.6 * Math.sin(2 * Math.PI * tongues * u + phase + (sign > 0 ? 0 : 1.7));
    return [sign * half(u) + lean * u * u + wave, y];
  });
  const right = side(1), left = side(-1);
  return [...right.slice(0, -1), [lean, -h], ...left.slice(0, -1).reverse()];
}

/// A loop of cloud() (from its top, clockwise) run as flame() runs (from the foot, up the right
/// side): the smokey flame turning into a puff in-betweens point to matching point.
const asFlame = (pts) => { const b = pts.length / 2; return [...pts.slice(0, b + 1).reverse(), ...pts.slice(b + 1).reverse()]; };

/// A drop travelling up: a round head ahead (-y) drawn out into a pointed tail behind (+y),
/// its sides bowing out a little; seen from `yaw` its glint moves round and its body narrows
/// a little side-on.
function dropCurves(yaw, ink) {
  const r = 8.5, tail = 30, narrow = 0.82 + 0.18 * Math.abs(Math.cos((yaw * Math.PI) / 180));
  const phi = Math.asin(r / tail);  // where the sides leave the head (tangent from the tail's tip)
  const head = Array.from({ length: 25 }, (_, i) => {
    const a = phi - ((Math.PI + 2 * phi) * i) / 24;  // from the right side's tangent over the top to the left's
    return [r * Math.cos(a), r * Math.sin(a)];
  });
  const side = (x0, y0, sign) => Array.from({ length: 6 }, (_, i) => {
    const t = (i + 1) / 7;
    return [x0 * (1 - t) + sign * 1.6 * Math.sin(Math.PI * t), y0 + (tail - y0) * t];
  });
  const [hx, hy] = head.at(-1);
  const body = [...side(head[0][0], head[0][1], 1).reverse(), ...head.slice(1, -1), ...side(hx, hy, -1), [0, tail]]
    .map(([x, y]) => [narrow * x, y]);
  const g = Math.sin((yaw * Math.PI) / 180) * 3.5 - 2.5;
  const glint = loop(() => 2.4, 12, [0.8, 1.2], [g, -2.5]);
  return [
    { id: 'body', points: startAtTail(body), closed: true, colour: ink.line, fill: ink.fill, width: 2.2, depth: 1 },
    { id: 'glint', points: glint, closed: true, colour: '#ffffff', fill: '#ffffff', width: 1, depth: 0 },
  ];
}
/// The loop started at its tail's tip (its last point): the pen starts and ends at the corner.
const startAtTail = (pts) => [pts.at(-1), ...pts.slice(0, -1)];

/// A model of the extremes `views` ([{yaw, pitch, age}]), each drawn by `curvesAt(view)`
/// ([{id, points, closed, colour, fill, width, depth, alpha}]); curve ids prefixed by the model's.
export function componentModel(core, id, name, views, curvesAt) {
  const extremes = views.map((v) => {
    const curves = curvesAt(v).map((c) => ({ ...c, id: `${id}-${c.id}` }));
    const e = extreme(core, `${id}-y${v.yaw}-x${v.pitch}-a${v.age}`, [v.yaw, v.pitch, v.age], curves, PAN);
    // Colour alpha is in-betweened with the rest of the style: a fading extreme is drawn faint.
    const alphaOf = Object.fromEntries(curves.map((c) => [c.id, c.alpha ?? 1]));
    for (const s of e.curves) {
      const a = alphaOf[s.id];
      s.style.color[3] = a;
      if (s.style.fill) s.style.fill[3] = Math.round(s.style.fill[3] * a * 1e4) / 1e4;
    }
    return e;
  });
  return { id, name, blend: 'linear', channels: GAS_CHANNELS, extremes, parts: [] };
}

const ages = (list, yaws = [0]) => yaws.flatMap((yaw) => list.map((age) => ({ yaw, pitch: 0, age })));

/// A smoke puff: young it is small and dense, then it swells and thins to nothing (fig. 9.3 e-f).
/// `ink`: {line, fill}; two views (front, back) so the scallops differ as the view turns.
export function smokePuff(core, id, name, ink, { R = [12, 26, 40], alpha = [0.95, 0.75, 0] } = {}) {
  return componentModel(core, id, name, ages([0, 50, 100], [0, 180]), ({ yaw, age }) => {
    const k = age / 50;
    const lobes = 6 + Math.round(2 * wobble(yaw, 3, id.length));
    return [{ id: 'puff', points: cloud(R[k], lobes, 6.28 * wobble(yaw, age, 1), [1.05, 0.95], [0, 0], 0.13 + 0.06 * k),
      closed: true, colour: ink.line, fill: ink.fill, width: 2.6 + 0.6 * k, alpha: alpha[k], depth: 0 }];
  });
}

/// Flame styles of the CARTOON word and the barbecue (dissertation 9.4): colours of the body
/// and its core, the outline's ink and width, and what the flame turns into at the end.
export const FLAME_STYLES = {
  traditional: { line: '#c2410c', fill: '#f7941d', core: '#ffe27a', width: 1.8, old: { line: '#9a2a0a', fill: '#d9480f' } },
  cartoon: { line: '#2b1204', fill: '#ffb21a', core: '#fff3a0', width: 5.5, old: { line: '#2b1204', fill: '#f05a1a' } },
  smokey: { line: '#7a2e0e', fill: '#ee7a2b', core: '#ffd36b', width: 2, old: { line: '#5e5a57', fill: '#8d8985' }, smoke: true },
  // A gas flame: taller and narrower, licking more, so it does not read as a drop of water.
  bluish: { line: '#1c4fa8', fill: '#4da3ff', core: '#e3f6ff', width: 1.8, old: { line: '#1a3c7d', fill: '#3f6fd8' }, tall: 1.45, lick: 1.6 },
};

/// A flame through its life (fig. 9.3 a-b): born small and bright, full and licking at 35,
/// thinning and leaning into a wisp (or, smokey, a grey puff) that fades out at 100.
export function flameComponent(core, id, name, style, variant = 0) {
  const s = FLAME_STYLES[style];
  const life = [
    { age: 0, h: 22, w: 10, lean: 0, lick: 0.15, alpha: 1, ink: s },
    { age: 35, h: 62, w: 21, lean: 4, lick: 0.3, alpha: 1, ink: s },
    { age: 70, h: 58, w: 15, lean: 10, lick: 0.45, alpha: 0.9, ink: s.smoke ? s.old : s },
    { age: 100, h: 34, w: 7, lean: 14, lick: 0.5, alpha: 0, ink: s.old },
  ];
  return componentModel(core, id, name, life.map(({ age }) => ({ yaw: 0, pitch: 0, age })), ({ age }) => {
    const L = life.find((l) => l.age === age);
    const phase = 2.1 * variant + age / 30, taller = 1 + 0.12 * (variant % 3);
    const shape = { h: L.h * taller * (s.tall ?? 1), w: L.w / Math.sqrt(s.tall ?? 1), lean: L.lean * (variant % 2 ? -1 : 1), lick: L.lick * (s.lick ?? 1), phase };
    const body = s.smoke && age >= 70 ? asFlame(cloud(L.w * 1.5, 7, phase, [1, 1.1], [0, -L.h * 0.35])) : flame(shape);
    const coreShape = flame({ h: shape.h * 0.55, w: shape.w * 0.5, lean: shape.lean * 0.5, lick: shape.lick * 0.6, phase: phase + 0.8 });
    return [
      { id: 'body', points: body, closed: true, colour: L.ink.line, fill: L.ink.fill, width: s.width, alpha: L.alpha, depth: 1 },
      // The bright core has no outline of its own (its ink is its fill) and dies first.
      { id: 'core', points: coreShape, closed: true, colour: s.core, fill: s.core, width: 1, alpha: age >= 70 ? 0 : L.alpha, depth: 0 },
    ];
  });
}

/// A drop of water seen from four sides (fig. 9.3 c-d): its glint goes round as the view turns.
export function waterDrop(core, id, name) {
  const ink = { line: '#1d5fa6', fill: '#8ccfff' };
  return componentModel(core, id, name, [0, 90, 180, 270].map((yaw) => ({ yaw, pitch: 0, age: 0 })), ({ yaw }) => dropCurves(yaw, ink));
}

/// Foam (fig. 9.3 g): a flat froth that spreads and fades where the water lands.
export function foam(core, id, name) {
  return componentModel(core, id, name, ages([0, 100]), ({ age }) => {
    const k = age / 100;
    return [
      { id: 'froth', points: cloud(11 + 13 * k, 7, 1.3, [1.5, 0.75], [0, 0], 0.22), closed: true, colour: '#4a86b8', fill: '#f4fbff', width: 2, alpha: 1 - k, depth: 1 },
      { id: 'bubble', points: cloud(3.5 + 2 * k, 5, 0.4, [1, 1], [6 + 8 * k, -4], 0.1), closed: true, colour: '#4a86b8', fill: '#ffffff', width: 1.4, alpha: 1 - k, depth: 0 },
    ];
  });
}

/// A speedline (fig. 9.3 h): a streak along the flow, long in mid-life, short and faint at
/// both ends. Open, drawn from behind to ahead (the head at -y).
export function speedline(core, id, name) {
  return componentModel(core, id, name, ages([0, 50, 100]), ({ age }) => {
    const len = [22, 64, 30][age / 50], alpha = [0.6, 1, 0][age / 50];
    const points = Array.from({ length: 9 }, (_, i) => { const t = i / 8; return [1.5 * Math.sin(Math.PI * t), len * (0.6 - t)]; });
    return [{ id: 'streak', points, closed: false, colour: '#1d5fa6', width: 3.2, alpha, depth: 0 }];
  });
}
