// The two faces of the emotion examples (dissertation figs. 6.4 and 6.5), as a cartoonist draws
// them: a head outline and hair that turn with the head (the silhouette of a few rounded masses,
// the hair the part of a cap and a fall of hair seen in front of the skin), and features (eyes,
// pupils, brows, nose, mouth) drawn as flat shapes laid on the face: each sits at a point of the
// face that turns with the head and is narrowed as it turns away (never below a cartoon's
// minimum), kept inside the outline. The features have one design per emotion, drawn at the
// front only: the other viewpoints get the neutral design (the animator's hint), and the studio
// generates the rest. Model px: x right, y down, z away from the viewer at rest.
import { ellipsoid, hull, keepInside, outline, rayEntry, startAt, unionField } from './silhouette.mjs';
import { view } from './model_drawing.mjs';

export const EMOTIONS = ['neutral', 'smiling', 'laughing', 'troubled', 'surprised'];
const INK = '#33231c';
const PICTURE_BOTTOM = 717;  // picture px: just inside the camera's 720 px high frame


/// A ring of `n` points around an ellipse (centre [x, y], half-axes [rx, ry]), from the top, clockwise on screen.
const ellipse = ([x, y], [rx, ry], n = 24) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n;
  return [x + rx * Math.sin(a), y - ry * Math.cos(a)];
});


// ---- Feature designs (front view, px about the feature's anchor; for an eye or brow, u runs
// from the nose outwards) ----

/// An eye: upper lid from the inner corner (u = -w) to the outer one, lower lid back. `hu`, `hl`:
/// how far the lids arch above and below the corners' line (hl < 0: the lower lid pushed up, a
/// laughing crescent); `inner`, `outer`: the corners' heights.
function eyeShape({ w, hu, hl, inner = 0, outer = -2, n = 14 }) {
  const corner = (t) => inner + (outer - inner) * t;
  const upper = Array.from({ length: n }, (_, i) => { const t = i / (n - 1); return [-w + 2 * w * t, corner(t) - hu * Math.sin(Math.PI * t) ** 0.6]; });
  const lower = Array.from({ length: n - 2 }, (_, i) => { const t = 1 - (i + 1) / (n - 1); return [-w + 2 * w * t, corner(t) + hl * Math.sin(Math.PI * t) ** 0.7]; });
  return [...upper, ...lower];
}
/// A mouth: the upper lip's edge from the left corner to the right, the lower one back; `top`,
/// `bottom`: how far the edges bow (negative: up), `corners`: the corners' height, `round` < 1
/// rounds the corners off (an O).
function mouthShape({ w, top, bottom, corners = 0, dip = 0, round = 1, n = 12 }) {
  const edge = (t, bow) => corners * (1 - Math.sin(Math.PI * t)) + bow * Math.sin(Math.PI * t) ** round - dip * Math.sin(2 * Math.PI * t) ** 2;
  const upper = Array.from({ length: n }, (_, i) => { const t = i / (n - 1); return [-w + 2 * w * t, edge(t, top)]; });
  const lower = Array.from({ length: n - 2 }, (_, i) => { const t = 1 - (i + 1) / (n - 1); return [-w + 2 * w * t, edge(t, bottom)]; });
  return [...upper, ...lower];
}
/// An open line through `pts`, resampled to `n` points along a quadratic (for brows and lashes).
const bend = ([a, m, b], n = 9) => Array.from({ length: n }, (_, i) => {
  const t = i / (n - 1), s = 1 - t;
  return [s * s * a[0] + 2 * s * t * m[0] + t * t * b[0], s * s * a[1] + 2 * s * t * m[1] + t * t * b[1]];
});

/// The girl's features per emotion (fig. 6.4): eyes with a lash, pupils with a glint, a mouth.
const GIRL_FEATURES = {
  neutral: { eye: { w: 22, hu: 17, hl: 10 }, pupil: { at: [-2, -4], r: [9, 11] }, mouth: { w: 17, top: -1, bottom: 5, corners: -2 } },
  // Laughing at 40 %: a closed smile, not the half-open mouth the average would give.
  smiling: { eye: { w: 22, hu: 16, hl: 3, inner: 0, outer: -2 }, pupil: { at: [-1, -6], r: [8.5, 8] }, mouth: { w: 27, top: -3, bottom: 3, corners: -9 } },
  laughing: { eye: { w: 23, hu: 15, hl: -8, inner: 1, outer: 0 }, pupil: { at: [0, -10], r: [7, 2.5] }, mouth: { w: 33, top: -3, bottom: 30, corners: -9 } },
  troubled: { eye: { w: 20, hu: 9, hl: 9, inner: -5, outer: 2 }, pupil: { at: [-1, 1], r: [7.5, 7] }, mouth: { w: 19, top: 2, bottom: 6, corners: 7, dip: 3 } },
  surprised: { eye: { w: 19, hu: 23, hl: 18 }, pupil: { at: [0, -3], r: [5, 6] }, mouth: { w: 11, top: -13, bottom: 15, corners: 0, round: 0.5 } },
};
/// The boy's (fig. 6.5): round eyes, dot pupils, thick brows, a nose, a mouth.
const BOY_FEATURES = {
  neutral: { eye: { w: 16, hu: 16, hl: 14, outer: 0 }, pupil: { at: [-3, 0], r: [6, 7] }, brow: [[-18, -28], [0, -34], [18, -30]],
    nose: { lift: 0, wide: 1 }, mouth: { w: 20, top: 0, bottom: 3, corners: -1 } },
  laughing: { eye: { w: 17, hu: 13, hl: -5, outer: 0 }, pupil: { at: [0, -7], r: [5, 2] }, brow: [[-18, -34], [0, -42], [18, -36]],
    nose: { lift: -4, wide: 1.15 }, mouth: { w: 30, top: -4, bottom: 26, corners: -10 } },
  troubled: { eye: { w: 15, hu: 11, hl: 13, inner: -4, outer: 3 }, pupil: { at: [-2, 3], r: [5.5, 6] }, brow: [[-18, -38], [-2, -33], [18, -25]],
    nose: { lift: 0, wide: 1 }, mouth: { w: 18, top: 3, bottom: 6, corners: 8, dip: 3 } },
  surprised: { eye: { w: 15, hu: 20, hl: 18, outer: 0 }, pupil: { at: [0, 0], r: [4, 4.5] }, brow: [[-18, -40], [0, -49], [18, -42]],
    nose: { lift: 0, wide: 1 }, mouth: { w: 10, top: -12, bottom: 14, corners: 0, round: 0.5 } },
};

// ---- The characters' solids ----

const GIRL = {
  skin: [
    { c: [0, -35, 10], r: [100, 104, 104] },   // skull
    { c: [0, 25, -12], r: [90, 82, 80] },      // cheeks and jaw
    { c: [0, 88, -40], r: [38, 28, 30] },      // chin
    { c: [0, 28, -92], r: [11, 12, 14] },      // a button nose
  ],
  hairCap: { c: [0, -40, 12], r: [110, 114, 114] },
  fall: { c: [0, 70, 40], r: [104, 122, 62] },  // the hair falling behind, to the shoulders
  // Over the head: a fringe low on the forehead, the hairline sloping down behind to the nape.
  isHair: ([x, y, z]) => y < -52 + 0.0045 * x * x + 1.1 * Math.max(0, z + 10),
  skinColour: '#f8dcc6', hairColour: '#c4562b', hairInk: '#5e2312', neck: { r: [36, 40], y: [40, 190] },
  shoulders: { c: [0, 330, 20], r: [175, 150, 90], colour: '#5f8f6a', ink: '#24402c' },
  eyes: { x: 40, y: -6, z: -62 }, mouth: { y: 62, z: -76 }, features: GIRL_FEATURES, iris: '#3f6f3a', lashes: true,
};
const BOY = {
  skin: [
    { c: [0, -30, 10], r: [104, 100, 104] },
    { c: [0, 30, -10], r: [92, 80, 84] },
    { c: [0, 86, -36], r: [48, 28, 34] },
  ],
  hairCap: { c: [0, -42, 14], r: [112, 108, 114] },
  // The hairline: low over the forehead, lower at the temples, down to the nape at the back.
  isHair: ([x, y, z]) => y < -62 + 0.0035 * x * x + Math.min(100, 0.6 * Math.max(0, z + 60)) + 30 * Math.max(0, Math.abs(x) / 100 - 0.75),
  skinColour: '#f1cba8', hairColour: '#3b2a20', hairInk: '#1d130d', neck: { r: [40, 42], y: [40, 190] },
  shoulders: { c: [0, 330, 20], r: [185, 150, 95], colour: '#d8a23a', ink: '#5a3e0e' },
  ears: { y: 5, x: 96, z: 6 },
  eyes: { x: 38, y: -8, z: -64 }, nose: { y: 26, z: -90 }, mouth: { y: 62, z: -78 }, features: BOY_FEATURES, iris: '#2a1d16',
};

/// The hair over the head seen at `yaw`: where the cap's hair is met before the skin. (A fall of
/// hair hangs behind the head as a curve of its own: one shape of hair over the face and down the
/// sides would change its outline too much between views for the in-betweens to follow.)
function hairOutline(who, yaw) {
  const occluders = [...who.skin, { c: [0, 120, 0], r: [who.neck.r[0], 80, who.neck.r[1]] }];
  const field = ([X, Y]) => {
    const hair = rayEntry(yaw, X, Y, who.hairCap, who.isHair);
    if (hair === Infinity) return 0.5;
    return hair < Math.min(...occluders.map((m) => rayEntry(yaw, X, Y, m))) ? -0.5 : 0.5;
  };
  const loop = outline(field, [-150, -170, 150, 120], 1.5);
  const w = 3;  // a pen line over the grid's steps
  const smooth = loop.map((_, i) => [0, 1].map((k) => {
    let s = 0;
    for (let j = -w; j <= w; j++) s += loop[(i + j + loop.length) % loop.length][k];
    return s / (2 * w + 1);
  }));
  return startAt(smooth, [0, -200], { spacing: 3 });
}

/// The sides of an upright elliptic cylinder (the neck) seen at `yaw`, and its lower rim's front.
function neckOutline({ r: [rx, rz], y: [top, bottom] }, v) {
  const rim = (y) => Array.from({ length: 36 }, (_, i) => { const a = (2 * Math.PI * i) / 36; return v.project([rx * Math.cos(a), y, rz * Math.sin(a)]); });
  const low = rim(bottom).filter((p) => p[2] < 8).sort((a, b) => a[0] - b[0]);
  const left = low[0][0], right = low.at(-1)[0];
  return [[left, top], [left, bottom - 4], ...low.map((p) => [p[0], p[1]]), [right, bottom - 4], [right, top]];
}

/// A feature's design points laid on the face at `anchor`, facing along `normal`, at view `v`:
/// moved with the anchor, narrowed by how much it faces away (no less than `least`).
function lay(points, anchor, normal, v, least = 0.38) {
  const [ax, ay] = v.project(anchor);
  const t = v.turn(normal), f = -t[2] / Math.hypot(...t);
  const k = Math.max(least, f);
  return { points: points.map(([u, w]) => [ax + u * k, ay + w]), facing: f };
}

/// Every curve of `who` at Y rotation `yaw`, with the features of `emotion` (the neutral ones
/// unless given): [{id, points, closed, colour, fill, width, visible, depth}], about `centre`,
/// `scale` picture px per model px.
function faceCurves(who, yaw, emotion, centre, scale) {
  const v = view(yaw, 0, [0, 0]);
  const flat = (pts) => pts.map((p) => v.project(p).slice(0, 2));
  const field = unionField(who.skin.map((m) => hull(flat(ellipsoid(m.c, m.r, 32)))), 16);
  const curves = [];
  const add = (id, points, style) => curves.push({ id, points: points.map(([x, y]) => [scale * x + centre[0], scale * y + centre[1]]), colour: INK, ...style,
    width: scale * style.width });

  const s = who.shoulders;
  // The top of the body, cut straight along the bottom of the camera's 1280 x 720 picture (a bust).
  const cut = Math.min(s.c[1] + 0.6 * s.r[1], (PICTURE_BOTTOM - centre[1]) / scale);
  add('shoulders', hull(flat(ellipsoid(s.c, s.r, 28)).map(([x, y]) => [x, Math.min(y, cut)])), { closed: true, colour: s.ink, fill: s.colour, width: 4, depth: 400 });
  add('neck', neckOutline(who.neck, v), { closed: true, fill: who.skinColour, width: 3.5, depth: 300 });
  add('head', startAt(outline(field, [-170, -170, 170, 150], 1.5), flat([[0, 130, -40]])[0], { spacing: 3 }), { closed: true, fill: who.skinColour, width: 4, depth: 200 });
  add('hair', hairOutline(who, yaw), { closed: true, colour: who.hairInk, fill: who.hairColour, width: 3.5, depth: 100 });
  if (who.fall) {
    // The fall of hair behind the head and neck: the silhouette of the cap and the fall together.
    const fall = unionField([who.hairCap, who.fall].map((m) => hull(flat(ellipsoid(m.c, m.r, 32)))), 20);
    add('hair-back', startAt(outline(fall, [-170, -190, 170, 220], 2), [0, -200], { spacing: 3 }), { closed: true, colour: who.hairInk, fill: who.hairColour, width: 3.5, depth: 350 });
  }
  if (who.ears) {
    for (const side of [-1, 1]) {
      const e = who.ears, n = [side, 0, 0.2];
      const ear = lay(ellipse([0, 0], [15, 24], 20), [side * e.x, e.y, e.z], n, v, 0.3);
      add(`ear-${side < 0 ? 'right' : 'left'}`, ear.points, { closed: true, fill: who.skinColour, width: 3, depth: ear.facing > -0.2 ? 95 : 350, visible: ear.facing > -0.5 });
    }
  }

  const design = who.features[emotion];
  for (const side of [-1, 1]) {
    const name = side < 0 ? 'right' : 'left';  // the model's own right is on the viewer's left at rest
    const e = who.eyes, anchor = [side * e.x, e.y, e.z], normal = [side * 0.45, 0, -1];
    const mirror = (pts) => pts.map(([u, w]) => [side * u, w]);  // u away from the nose
    const eye = lay(mirror(eyeShape(design.eye)), anchor, normal, v);
    const seen = eye.facing > 0.12;
    const inside = (pts) => keepInside(pts, field, 5);
    add(`eye-${name}`, inside(eye.points), { closed: true, fill: '#ffffff', width: 2.5, visible: seen, depth: 60 });
    const p = design.pupil;
    const pupil = lay(mirror(ellipse(p.at, p.r, 16)), anchor, normal, v);
    add(`pupil-${name}`, inside(pupil.points), { closed: true, colour: '#1b1412', fill: who.iris, width: 1.5, visible: seen, depth: 59 });
    // The glint on the same side of both pupils: the light comes from one place.
    const glint = lay(ellipse([side * p.at[0] + 0.35 * p.r[0], p.at[1] - 0.4 * p.r[1]], [Math.min(2.5, p.r[0] * 0.3), Math.min(2.5, p.r[1] * 0.3)], 8), anchor, normal, v);
    add(`glint-${name}`, inside(glint.points), { closed: true, colour: '#ffffff', fill: '#ffffff', width: 1, visible: seen, depth: 58 });
    if (who.lashes) {
      // A lash flicking out from the outer corner (it follows the corner in every emotion).
      const d = design.eye, corner = [d.w, d.outer ?? -2];
      const lash = lay(mirror(bend([corner, [corner[0] + 6, corner[1] - 3], [corner[0] + 10, corner[1] - 11]], 7)), anchor, normal, v);
      add(`lash-${name}`, lash.points, { closed: false, width: 4, visible: seen, depth: 57 });
      const blush = lay(ellipse([-side * 4, 0], [15, 8], 16), [side * 52, 30, -66], [side * 0.6, 0, -1], v, 0.3);
      add(`blush-${name}`, inside(blush.points), { closed: true, colour: '#f2a7a0', fill: '#f4b3aa', fillAlpha: 0.6, width: 1, visible: blush.facing > 0.2, depth: 90 });
    } else {
      const brow = lay(mirror(bend(design.brow)), [side * e.x, e.y - 6, e.z - 6], normal, v);
      add(`brow-${name}`, keepInside(brow.points, field, 4), { closed: false, colour: '#1d130d', width: 7, visible: brow.facing > 0.1, depth: 56 });
    }
  }
  const mouth = lay(mouthShape(design.mouth), [0, who.mouth.y, who.mouth.z], [0, 0.3, -1], v, 0.45);
  add('mouth', keepInside(mouth.points, field, 4), { closed: true, colour: '#6e2420', fill: '#b8463f', width: 2.5, depth: 50 });
  if (who.nose) {
    const n = design.nose;
    const hook = [[-6 * n.wide, -16], [-9 * n.wide, 2 + n.lift], [0, 8 + n.lift], [9 * n.wide, 3 + n.lift], [6 * n.wide, -2 + n.lift]];
    const nose = lay(hook, [0, who.nose.y, who.nose.z], [0, 0, -1], v, 0.5);
    add('nose', keepInside(nose.points, field, 3), { closed: false, width: 3.5, depth: 55 });
  } else {
    // The girl's nose is not part of her expressions: a small hook, the same in every emotion.
    const hook = [[-4, 2], [2, 7], [8, 3]];
    const nose = lay(hook, [0, 30, -92], [0, 0, -1], v, 0.5);
    add('nose', keepInside(nose.points, field, 3), { closed: false, width: 3, depth: 55 });
  }
  return curves;
}

/// The girl (or the boy) at Y rotation `yaw` with the features of `emotion`, about picture
/// point `centre` (the middle of the head), `scale` picture px per model px.
export const girlCurves = (yaw, emotion = 'neutral', centre = [640, 300], scale = 1) => faceCurves(GIRL, yaw, emotion, centre, scale);
export const boyCurves = (yaw, emotion = 'neutral', centre = [640, 300], scale = 1) => faceCurves(BOY, yaw, emotion, centre, scale);

/// The parts of each face: which curves each holds (the rest, head outline and hair, are the
/// whole model's).
export const GIRL_PARTS = {
  eyes: ['eye-left', 'eye-right', 'lash-left', 'lash-right'],
  pupils: ['pupil-left', 'pupil-right', 'glint-left', 'glint-right'],
  mouth: ['mouth'],
};
export const BOY_PARTS = {
  eyes: ['eye-left', 'eye-right'],
  pupils: ['pupil-left', 'pupil-right', 'glint-left', 'glint-right'],
  eyebrows: ['brow-left', 'brow-right'],
  nose: ['nose'],
  mouth: ['mouth'],
};
