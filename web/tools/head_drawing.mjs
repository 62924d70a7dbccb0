// The head of make_head_example.mjs seen at a Y rotation, as an animator draws its extremes: the
// outline is the silhouette of a head built from a few rounded masses (skull, face, cheekbones,
// brow, nose, lips, chin), so it changes with the turn (the nose and chin come out of the outline
// in profile, the back of the skull grows); the hair is the part of a cap that is seen in front
// of the skin; eyes, brows, mouth and ears are curves on the head's surface, hidden where they
// turn away, kept inside the outline. Model px: x right, y down, z away from the viewer at rest.
import { ellipsoid, hull, keepInside, outline, rayEntry, startAt, unionField } from './silhouette.mjs';
import { facing, rad, view } from './model_drawing.mjs';

export const CENTRE = [640, 318];
const SCALE = 1.2;  // model px per px of the masses below
const INK = '#3a2a22', SKIN = '#f6d7bd', HAIR = '#5b3a29', HAIR_INK = '#2e1d14';

const SKULL = { c: [0, -45, 12], r: [98, 115, 118] };
const SKIN_MASSES = [
  SKULL,
  { c: [0, 35, -22], r: [80, 95, 84] },  // face and jaw
  { c: [58, 5, -48], r: [34, 28, 40] }, { c: [-58, 5, -48], r: [34, 28, 40] },  // cheekbones
  { c: [0, -42, -92], r: [70, 16, 20] },  // brow
  { c: [0, 72, -96], r: [30, 16, 14] },  // lips
  { c: [0, 116, -66], r: [28, 22, 24] },  // chin
];
const NOSE = [[0, -38, -108], [10, -30, -104], [-10, -30, -104], [0, 28, -138], [12, 30, -122], [-12, 30, -122],
  [0, 44, -114], [19, 40, -100], [-19, 40, -100]];
const HAIR_CAP = { c: [0, -47, 10], r: [106, 123, 127] };
/// Whether a point of the cap is hair: above the hairline, which rises from the forehead to the
/// temples, comes down in front of the ear (the sideburn) and passes behind it to the nape.
const isHair = ([x, y, z]) => y < -92 + 0.3 * (z + 100) + 0.002 * x * x || (z > -6 && y < 4 + 0.9 * (z + 6));

const ring = (y, c, [rx, rz], n = 24) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n;
  return [c[0] + rx * Math.cos(a), y, c[1] + rz * Math.sin(a)];
});


/// The hair seen at `yaw`: the cap's region in front of every skin mass, traced and smoothed.
function hairOutline(yaw) {
  const field = ([X, Y]) => {
    const hair = rayEntry(yaw, X, Y, HAIR_CAP, isHair);
    if (hair === Infinity) return 0.5;
    const skin = Math.min(...SKIN_MASSES.map((m) => rayEntry(yaw, X, Y, m)));
    return hair < skin ? -0.5 : 0.5;
  };
  const loop = outline(field, [-140, -185, 140, 90], 1);
  // Average out the grid's steps (a pen line over it).
  const w = 4;
  const smooth = loop.map((_, i) => [0, 1].map((k) => {
    let s = 0;
    for (let j = -w; j <= w; j++) s += loop[(i + j + loop.length) % loop.length][k];
    return s / (2 * w + 1);
  }));
  return startAt(smooth, [0, -200], { spacing: 2.5 });
}

/// Clips a polygon to a convex one (Sutherland-Hodgman); `clip` in either direction.
function clipConvex(poly, clip) {
  let area = 0;
  clip.forEach(([x, y], i) => { const [u, w] = clip[(i + 1) % clip.length]; area += x * w - u * y; });
  const sign = Math.sign(area);
  let out = poly;
  for (let i = 0; i < clip.length && out.length; i++) {
    const a = clip[i], b = clip[(i + 1) % clip.length];
    const side = (p) => sign * ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]));
    const input = out;
    out = [];
    input.forEach((p, k) => {
      const q = input[(k + 1) % input.length];
      const sp = side(p), sq = side(q);
      if (sp >= 0) out.push(p);
      if ((sp >= 0) !== (sq >= 0)) { const t = sp / (sp - sq); out.push([p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t]); }
    });
  }
  return out;
}


/// A point on an eyeball (centre e, radius r) in the direction of horizontal angle a (0 ahead,
/// + towards the side `s`) and vertical angle b (+ up).
const onEye = (e, r, s, a, b) => [e[0] + s * r * Math.sin(a) * Math.cos(b), e[1] - r * Math.sin(b), e[2] - r * Math.cos(a) * Math.cos(b)];

/// Every curve of the head at Y rotation `yaw`: [{id, points, closed, colour, fill, width, visible, depth}].
export function headCurves(yaw) {
  const v = view(yaw, 0, [0, 0]);
  const flat = (pts) => pts.map((p) => v.project(p).slice(0, 2));
  const at = (pts) => pts.map(([x, y]) => [SCALE * x + CENTRE[0], SCALE * y + CENTRE[1]]);
  const skinHulls = [...SKIN_MASSES.map((m) => hull(flat(ellipsoid(m.c, m.r, 32)))), hull(flat(NOSE))];
  const field = unionField(skinHulls, 18);
  const head = startAt(outline(field, [-160, -180, 160, 160], 1.5), flat([[0, 142, -60]])[0], { spacing: 2.5 });
  const curves = [];
  const add = (id, points, style) => curves.push({ id, points: at(points), ...style });
  const side = (s) => (s > 0 ? 'left' : 'right');  // the model's own left is on the viewer's right at rest

  add('head', head, { closed: true, colour: INK, fill: SKIN, width: 4, depth: 200 });
  add('hair', hairOutline(yaw), { closed: true, colour: HAIR_INK, fill: HAIR, width: 3, depth: 150 });

  // Neck and collar: upright elliptic cylinders, drawn as their sides and the front half of a
  // ring (the same points in every view, so the in-betweens do not fold).
  const frontArc = (y, c, r, from, to) => {
    const pts = ring(y, c, r, 72).map((p, i) => ({ i, p: v.project(p) }));
    const left = pts.reduce((a, b) => (b.p[0] < a.p[0] ? b : a)).i, right = pts.reduce((a, b) => (b.p[0] > a.p[0] ? b : a)).i;
    const span = (right - left + 72) % 72, front = pts[(left + Math.round(span / 2)) % 72].p[2] < 0;
    const step = front ? 1 : -1, count = front ? span : 72 - span;
    const arc = Array.from({ length: 17 }, (_, k) => pts[(left + step * Math.round((k * count) / 16) + 72 * 4) % 72].p.slice(0, 2));
    return from === 'left' ? arc.slice(0, to) : [...arc].reverse();
  };
  const neckBottom = frontArc(228, [0, 8], [46, 52], 'left'), neckTop = frontArc(40, [0, 34], [44, 50], 'left');
  add('neck', [neckTop[0], ...neckBottom, neckTop.at(-1)], { closed: true, colour: INK, fill: '#eec5a6', width: 3.5, depth: 250 });
  const collarBottom = frontArc(240, [0, 14], [70, 76], 'left'), collarTop = frontArc(196, [0, 16], [62, 68], 'right');
  add('collar', [...collarBottom, ...collarTop], { closed: true, colour: '#26313f', fill: '#4d6a8a', width: 3.5, depth: 240 });

  for (const s of [1, -1]) {
    // Ears: the helix's rim in the ear's plane (w back along z, v down), standing out more at
    // the back; seen edge-on from the front (behind the head, only the rim showing past it).
    const rim = Array.from({ length: 40 }, (_, i) => {
      const t = (2 * Math.PI * i) / 40;
      const w = 10 + 15 * Math.cos(t) + 3 * Math.cos(2 * t), vv = -4 + 36 * Math.sin(t) - 4 * Math.cos(t);
      return [s * (90 + 0.5 * (w + 6)), vv, w];
    });
    const inner = Array.from({ length: 14 }, (_, i) => {
      const t = -1.4 + (3.6 * i) / 13;
      return [s * (92 + 0.3 * (8 + 6 * Math.cos(t))), 2 + 17 * Math.sin(t), 8 + 8 * Math.cos(t)];
    });
    const n = v.turn([s, 0, 0.25]);
    const toward = n[2] / Math.hypot(...n);  // < 0: the ear faces the viewer
    const front = toward < -0.3;
    add(`ear-${side(s)}`, flat(rim), { closed: true, colour: INK, fill: '#efc3a3', width: 3, visible: toward < 0.6, depth: front ? 100 : 300 });
    add(`ear-${side(s)}-inner`, flat(inner), { closed: false, colour: INK, width: 2, visible: front, depth: front ? 95 : 300 });

    // Eyes: lids on the eyeball from the inner corner to the outer one, the iris inside them.
    const e = [s * 34, -10, -80], r = 28;
    const upper = Array.from({ length: 12 }, (_, i) => { const u = i / 11; return onEye(e, r, s, -0.45 + 1.55 * u, 0.36 * Math.sin(Math.PI * u ** 0.9)); });
    const lower = Array.from({ length: 12 }, (_, i) => { const u = 1 - i / 11; return onEye(e, r, s, -0.45 + 1.55 * u, -0.24 * Math.sin(Math.PI * u)); });
    const lids = flat([...upper, ...lower.slice(1, -1)]);
    const seen = facing(v, [s * 0.45, 0, -1], 0.12);
    add(`eye-${side(s)}`, keepInside(lids, field), { closed: true, colour: INK, fill: '#ffffff', width: 2.5, visible: seen, depth: 80 });
    const iris = flat(Array.from({ length: 20 }, (_, i) => { const t = (2 * Math.PI * i) / 20; return onEye(e, r, s, 0.25 + 0.3 * Math.cos(t), 0.3 * Math.sin(t)); }));
    const inLids = clipConvex(hull(iris), hull(keepInside(lids, field)));
    add(`iris-${side(s)}`, inLids.length >= 3 ? inLids : hull(iris), { closed: true, colour: '#1c1c22', fill: '#3d2b22', width: 1.5, visible: seen, depth: 79 });
    const brow = flat(Array.from({ length: 10 }, (_, i) => {
      const u = i / 9, x = s * (16 + 54 * u);
      return [x, -46 - 9 * Math.sin(Math.PI * (0.2 + 0.8 * u)), -110 + 38 * u * u];
    }));
    add(`brow-${side(s)}`, keepInside(brow, field, 3), { closed: false, colour: HAIR_INK, width: 5, visible: facing(v, [s * 0.6, -0.2, -1], 0.1), depth: 70 });
  }

  // The nose: down the side that turns away, under the tip, round the near nostril; in profile,
  // where the ridge is the outline, only the nostril's wing.
  const far = Math.sin(rad(yaw)) < -0.01 ? -1 : 1;
  const nosePath = [[6, -22, -110], [10, 4, -122], [11, 25, -128], [4, 38, -126], [-6, 42, -118], [-16, 38, -106], [-18, 29, -103]]
    .map(([x, y, z]) => [far * x, y, z]);
  const profile = Math.abs(Math.sin(rad(yaw))) > 0.9;
  const wing = [[-4, 42, -116], [-14, 42, -110], [-20, 36, -104], [-18, 28, -104], [-10, 26, -108]].map(([x, y, z]) => [far * x, y, z]);
  add('nose', keepInside(flat(profile ? wing : nosePath), field, 3), { closed: false, colour: INK, width: 3, depth: 60 });
  const mouth = flat(Array.from({ length: 11 }, (_, i) => { const t = i / 5 - 1; return [26 * t, 76 - 3 * (1 - t * t), -108 + 22 * t * t]; }));
  add('mouth', keepInside(mouth, field, 3), { closed: false, colour: '#8d3b34', width: 3, depth: 60 });
  return { curves, field };
}
