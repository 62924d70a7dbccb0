// Regenerates the approximate-3D examples (dissertation chapter 5, section 5.4) in
// public/examples/ through the wasm core, after building the app module:
// `node web/tools/make_approx_examples.mjs` (INK_APPROX_RAW=1 writes the saved form unchecked
// when the core cannot read format 11 yet).
// Every object is drawn as an ellipse (Auto builds an ellipsoid), posed per extreme; the inked
// outlines are the posed objects' silhouettes; the paint is laid once, in one extreme, onto the
// objects, and the core places it in the others:
// - approx-head: a head of rounded forms (head, hat, nose, ears, eyes, mouth) in three extremes
//   turning it, an untidy beard and moustache painted in the first (fig. 5.5);
// - approx-airplane: fuselage, wings, tail and cockpit as flattened ellipsoids, two extremes,
//   painted with brush strokes (fig. 5.7);
// - approx-bird: an exotic bird whose wing is paint only, no curves (fig. 5.9);
// - approx-moon: a sphere painted pointillist with many small coloured dabs, turning (fig. 5.11).
import { writeFileSync } from 'node:fs';

import { loadCore, root } from '../test/support/load_core.mjs';
import { CHANNELS, keys, modelProject, write } from './model_drawing.mjs';
import { ellipseForm, frontAt, rotationOf } from './approx_forms.mjs';
import { approxModel } from './approx_model.mjs';
import { paintInView, paintOnSurface, paintStyle, random } from './approx_paint.mjs';

const core = await loadCore();
core.resize(2000, 1400, 1);  // room on the screen for every curve while it is drawn
const need = (r, what) => { if (!r.ok) throw new Error(`${what}: ${r.error}`); return r.value; };
const YAW = [CHANNELS[0]];

/// Opens the built model with its paint as a project of `frames` frames, one instance keyed by
/// `keyed(instanceId)`, and writes it in format 11, read back through the core so the file is
/// exactly what the studio saves.
function writeApprox(name, built, paint, frames, keyed, extra) {
  need(core.loadProject(JSON.stringify(modelProject(name, [built.model], frames))), name);
  need(core.setOutput(1280, 720, 'paper', false), 'output');
  const inst = need(core.addInstance(built.model.id), `instance of ${built.model.id}`);
  keyed(inst);
  const project = JSON.parse(core.saveProject());
  project.models[0].approx = { ...built.approx, paint };
  project.version = Math.max(project.version, 11);
  const particles = paint.reduce((n, s) => n + s.particles.radius.length, 0);
  const read = core.loadProject(JSON.stringify(project));
  if (!read.ok && process.env.INK_APPROX_RAW) {
    // A core without format 11 yet: the saved form as the contract describes it, unchecked.
    writeFileSync(`${root}public/examples/${name}.inkbetween.json`, `${JSON.stringify(project)}\n`);
    console.log(`wrote ${name} raw, ${particles} particles (the core refused it: ${read.error})`);
    return;
  }
  need(read, `${name} with its objects`);
  const back = JSON.parse(core.saveProject());
  if (!back.models[0].approx) throw new Error(`${name}: the core does not keep the objects (format ${back.version})`);
  write(core, name, `${extra}, ${particles} particles`);
}

/// A paint stroke painted in `extreme` on `on` (object ids), refused if many dabs missed.
function painted(built, extreme, on, args) {
  const { stroke, missed } = paintInView({ ...args, targets: built.targets(extreme, on) });
  const n = stroke.particles.radius.length;
  if (!n || missed > 0.1 * (n + missed)) throw new Error(`${args.id}: ${missed} of ${n + missed} dabs missed ${on}`);
  return stroke;
}

/// `place` of a small part drawn at (x, y) sitting on `form`'s front there: its centre `out` px
/// proud of the surface along the normal, its own front (-z) turned to face along the normal.
function sitOn(form, [x, y], out = 0) {
  const { position: p, normal: n } = frontAt(form, x, y);
  const deg = (r) => (r * 180) / Math.PI;
  return { translate: [p[0] + out * n[0] - x, p[1] + out * n[1] - y, p[2] + out * n[2]],
    rotate: [deg(Math.atan2(-n[0], -n[2])), deg(Math.asin(n[1])), 0] };
}

// ---- A head turning, with a beard and moustache painted once (fig. 5.5) ----
{
  const C = [640, 385];
  const head = { centre: C, a: 128, b: 104, angle: 90 };
  const headForm = ellipseForm(head);
  const SKIN = '#f3d2b5', INK = '#3b2a20';
  const part = (id, name, form, style, place) => ({ id, name, form, place, colour: INK, width: 3, ...style });
  const objects = [
    part('head', 'head', head, { fill: SKIN, width: 4 }),
    part('ear-left', 'left ear', { centre: [C[0] - 104, C[1] - 2], a: 30, b: 15, angle: 95, depth: 0.6 }, { fill: '#eab996' }, { translate: [0, 0, 16] }),
    part('ear-right', 'right ear', { centre: [C[0] + 104, C[1] - 2], a: 30, b: 15, angle: 85, depth: 0.6 }, { fill: '#eab996' }, { translate: [0, 0, 16] }),
    part('eye-left', 'left eye', { centre: [C[0] - 32, C[1] - 30], a: 15, b: 11, angle: 90, depth: 0.5 }, { fill: '#ffffff', width: 2.5 },
      sitOn(headForm, [C[0] - 32, C[1] - 30], 0.5)),
    part('eye-right', 'right eye', { centre: [C[0] + 32, C[1] - 30], a: 15, b: 11, angle: 90, depth: 0.5 }, { fill: '#ffffff', width: 2.5 },
      sitOn(headForm, [C[0] + 32, C[1] - 30], 0.5)),
    part('pupil-left', 'left pupil', { centre: [C[0] - 30, C[1] - 27], a: 6, b: 5.5, angle: 90, depth: 0.5 }, { colour: '#1d1612', fill: '#2a1f18', width: 1.5 },
      sitOn(headForm, [C[0] - 30, C[1] - 27], 4.5)),
    part('pupil-right', 'right pupil', { centre: [C[0] + 34, C[1] - 27], a: 6, b: 5.5, angle: 90, depth: 0.5 }, { colour: '#1d1612', fill: '#2a1f18', width: 1.5 },
      sitOn(headForm, [C[0] + 34, C[1] - 27], 4.5)),
    part('mouth', 'mouth', { centre: [C[0], C[1] + 50], a: 28, b: 8, angle: 0, depth: 0.5 }, { colour: '#5e2620', fill: '#9c3d33', width: 2.5 },
      sitOn(headForm, [C[0], C[1] + 50], 1)),
    part('nose', 'nose', { centre: [C[0], C[1] - 2], a: 24, b: 19, angle: 90, depth: 1 }, { fill: '#eebf9d' },
      sitOn(headForm, [C[0], C[1] - 2], 10)),
    // The hat: a crown on a brim, the brim a thin disc laid nearly flat (drawn upright, tipped
    // back by the pose), both set over the top of the head.
    part('hat-brim', 'hat brim', { centre: [C[0], C[1] - 112], a: 150, b: 136, angle: 0, depth: 0.08 }, { colour: '#231a16', fill: '#4b3b33' },
      { rotate: [0, 76, 0], translate: [0, 0, 6] }),
    part('hat-crown', 'hat crown', { centre: [C[0], C[1] - 150], a: 84, b: 56, angle: 0, depth: 1 }, { colour: '#231a16', fill: '#5d4a40' },
      { translate: [0, 0, 6] }),
  ];
  const place = (id) => objects.find((o) => o.id === id).place ?? {};
  // The whole model a size up in every pose, so the head fills the camera's frame; the paint's
  // gestures below are laid out on the head at rest and seen through that scale.
  const K = 1.3, SIZE = [K, K, K];
  const seen = (lines) => lines.map((l) => l.map(([x, y]) => [C[0] + K * (x - C[0]), C[1] + K * (y - C[1])]));
  // The eyes look where the head turns; the hat sits on top whatever the turn.
  const extremes = [
    { id: 'e1', coords: [0, 0], model: { scale: SIZE }, order: { 'hat-crown': -200, 'hat-brim': -190 } },
    { id: 'e2', coords: [30, 0], model: { rotate: [30, 0, 0], scale: SIZE }, order: { 'hat-crown': -200, 'hat-brim': -190 } },
    { id: 'e3', coords: [330, 0], model: { rotate: [-30, 0, 6], scale: SIZE }, order: { 'hat-crown': -200, 'hat-brim': -190 },
      objects: { 'hat-brim': { ...place('hat-brim'), rotate: [0, 70, -4] } } },
  ];
  const built = approxModel(core, { id: 'approx-head', name: 'head', channels: CHANNELS, pivot: [C[0], C[1], 0], objects, extremes });

  // The beard: curly hairs from the jaw down, in the first extreme (seen from the front).
  const rand = random(5);
  const inHead = ([x, y], by) => ((x - C[0]) / (head.b * by)) ** 2 + ((y - C[1]) / (head.a * by)) ** 2 < 1;
  const hairs = (count, region, length, curl) => {
    const out = [];
    while (out.length < count) {
      const p = [C[0] + (rand() * 2 - 1) * 100, C[1] + 20 + rand() * 110];
      if (!region(p)) continue;
      const side = Math.sign(p[0] - C[0]) || 1, bend = curl * (rand() - 0.3) * side;
      const line = [];
      for (let k = 0; k <= 6; k++) {
        const t = k / 6, a = Math.PI / 2 - 0.5 * side * (p[0] - C[0]) / 100 + bend * t;
        line.push(k ? [line[k - 1][0] + (length / 6) * Math.cos(a), line[k - 1][1] + (length / 6) * Math.sin(a)] : p);
      }
      if (line.every((q) => inHead(q, 0.98))) out.push(line);
    }
    return out;
  };
  const mouthGap = ([x, y]) => Math.abs(x - C[0]) < 34 && Math.abs(y - (C[1] + 50)) < 13;
  const jaw = (p) => inHead(p, 0.95) && (p[1] > C[1] + 30 || (Math.abs(p[0] - C[0]) > 62 && p[1] > C[1] + 12)) && !mouthGap(p);
  const beard = [['beard-dark', '#3a2618', 110], ['beard-light', '#7a5232', 70]].map(([id, colour, count], s) =>
    painted(built, 'e1', ['head'], { id, primitive: 'head', style: paintStyle(colour, { alpha: 0.9, width: 3.4, softness: 0.4, seed: 11 + s }),
      gestures: seen(hairs(count, jaw, 16 + 6 * s, 1.6)), radius: 1.7 * K, opacity: 0.9 }));
  // The moustache: two bushy bunches from under the nose, swept out and down over the corners
  // of the mouth (kept above the mouth's middle line).
  const moustache = [-1, 1].flatMap((side) => Array.from({ length: 26 }, (_, i) => {
    const x0 = C[0] + side * (2 + 14 * rand()), y0 = C[1] + 22 + 7 * rand();
    const reach = 22 + 20 * rand(), droop = 5 + 9 * rand();
    return Array.from({ length: 7 }, (_, k) => {
      const t = k / 6;
      return [x0 + side * reach * t, Math.min(C[1] + 44, y0 + droop * t * t + 1.5 * Math.sin(3 * t + i))];
    });
  }));
  const tache = painted(built, 'e1', ['head'], { id: 'moustache', primitive: 'mouth', style: paintStyle('#3a2618', { alpha: 0.9, width: 3, softness: 0.4, seed: 17 }),
    gestures: seen(moustache), radius: 1.5 * K, opacity: 0.9 });
  writeApprox('approx-head', built, [...beard, tache], 72, (inst) => {
    // Front, a turn to our right (held), across to the left (held), and home.
    keys(core, inst, 'yaw', [[0, 0, 'hold'], [6, 0], [20, 30, 'hold'], [30, 30], [46, -30, 'hold'], [56, -30], [71, 0]]);
  }, '(turning, beard and moustache painted once)');
}

// ---- An airplane: fuselage, wings, tail and cockpit as flattened ellipsoids (fig. 5.7) ----
{
  // Drawn from above at rest (nose to the right, up towards the viewer: -z); the poses turn it
  // on its side and round, so the wings' flatness shows.
  const C = [640, 360];
  const INK = '#27313c';
  const part = (id, name, form, fill, place, style = {}) => ({ id, name, form, fill, place, colour: INK, width: 3, ...style });
  const objects = [
    part('fuselage', 'fuselage', { centre: C, a: 215, b: 36, angle: 0, depth: 1 }, '#dfe6ec'),
    part('wing-left', 'left wing', { centre: [C[0] + 10, C[1] - 122], a: 128, b: 40, angle: 80, depth: 0.14 }, '#c9d3dc'),
    part('wing-right', 'right wing', { centre: [C[0] + 10, C[1] + 122], a: 128, b: 40, angle: 100, depth: 0.14 }, '#c9d3dc'),
    part('tail-left', 'left tailplane', { centre: [C[0] - 175, C[1] - 48], a: 54, b: 20, angle: 72, depth: 0.16 }, '#c9d3dc'),
    part('tail-right', 'right tailplane', { centre: [C[0] - 175, C[1] + 48], a: 54, b: 20, angle: 108, depth: 0.16 }, '#c9d3dc'),
    // The fin is drawn flat like the rest and stood up on the tail (turned about the fuselage).
    part('fin', 'fin', { centre: [C[0] - 180, C[1]], a: 58, b: 32, angle: -8, depth: 0.14 }, '#c9d3dc', { rotate: [0, 90, 0], translate: [0, 0, -44] }),
    part('cockpit', 'cockpit', { centre: [C[0] + 95, C[1]], a: 46, b: 20, angle: 0, depth: 1 }, '#8fb7d6', { translate: [0, 0, -26] }),
    // The propeller's disc: drawn face on, turned to face forward, filled faintly (a blur).
    part('propeller', 'propeller', { centre: [C[0] + 222, C[1]], a: 62, b: 62, angle: 0, depth: 0.05 }, '#9aa6b0', { rotate: [90, 0, 0] },
      { fillAlpha: 0.3, width: 1.5 }),
  ];
  // The cockpit and fin stand on top of the fuselage: seen from above they are in front of it
  // whichever way it points.
  const PLANE_ORDER = { cockpit: -300, fin: -250 };
  const extremes = [
    { id: 'e1', coords: [0, 0], model: { rotate: [30, -58, 0] }, order: PLANE_ORDER },
    { id: 'e2', coords: [60, 0], model: { rotate: [-40, -42, 0] }, order: PLANE_ORDER },
  ];
  const built = approxModel(core, { id: 'approx-airplane', name: 'airplane', channels: CHANNELS, pivot: [C[0], C[1], 0], objects, extremes });
  const view = built.posedIn('e1');
  const centreOf = (id) => view[built.indexOf(id)].o;
  // Brush strokes in the first extreme: long strokes along the fuselage (a red cheat line and
  // cream over it), the wings banded yellow at the tips, a roundel on each wing, the fin striped.
  const along = (from, to, n = 12) => Array.from({ length: n + 1 }, (_, k) => from.map((v, i) => v + ((to[i] - v) * k) / n));
  const nose = view[0].map.point([C[0] + 200, C[1], 0]), tail = view[0].map.point([C[0] - 200, C[1], 0]);
  const sideLines = (offsets) => offsets.map((d) => along([tail[0], tail[1] + d], [nose[0], nose[1] + d], 24));
  /// A point of an object's rest ellipse (s along its long axis towards the tip, w across, in
  /// semi-axes) as the first extreme shows it: gestures laid along a wing land on its top.
  const onForm = (id) => {
    const f = built.forms[built.indexOf(id)], p = view[built.indexOf(id)].map.point;
    const tip = Math.sign(f.E[1][0] * (f.centre[1] - C[1])) || 1;
    return (s, w) => p([0, 1, 2].map((i) => f.centre[i] + tip * s * f.E[i][0] + w * f.E[i][1])).slice(0, 2);
  };
  const ring = (at, s0, r, n = 28) => Array.from({ length: n + 1 }, (_, k) => {
    const t = (2 * Math.PI * k) / n;
    return at(s0 + r * Math.cos(t), 2.8 * r * Math.sin(t));
  });
  const paint = [
    painted(built, 'e1', ['fuselage'], { id: 'fuselage-cream', primitive: 'fuselage', style: paintStyle('#f4ead2', { alpha: 0.8, width: 9, softness: 0.5, seed: 21 }),
      gestures: sideLines([-22, -14, -6]), radius: 4.5, opacity: 0.8 }),
    painted(built, 'e1', ['fuselage'], { id: 'cheat-line', primitive: 'fuselage', style: paintStyle('#c0392b', { alpha: 0.95, width: 7, softness: 0.3, seed: 22 }),
      gestures: sideLines([2, 6]), radius: 3.5, opacity: 0.95 }),
    ...['wing-left', 'wing-right'].flatMap((w, k) => {
      const at = onForm(w);
      return [
        painted(built, 'e1', [w], { id: `${w}-band`, primitive: w, style: paintStyle('#f1c40f', { alpha: 0.9, width: 8, softness: 0.4, seed: 23 + k }),
          gestures: [-0.55, -0.3, -0.05, 0.2, 0.45].map((across) => Array.from({ length: 9 }, (_, i) => at(0.62 + 0.03 * i, across))), radius: 4, opacity: 0.9 }),
        painted(built, 'e1', [w], { id: `${w}-roundel`, primitive: w, style: paintStyle('#1f4e9a', { alpha: 0.95, width: 6, softness: 0.3, seed: 25 + k }),
          gestures: [ring(at, 0.3, 0.13), ring(at, 0.3, 0.09)], radius: 3, opacity: 0.95 }),
        painted(built, 'e1', [w], { id: `${w}-dot`, primitive: w, style: paintStyle('#d63a2f', { alpha: 1, width: 6, softness: 0.2, seed: 27 + k }),
          gestures: [ring(at, 0.3, 0.04, 14), ring(at, 0.3, 0.015, 8)], radius: 3, opacity: 1 }),
      ];
    }),
    painted(built, 'e1', ['fin'], { id: 'fin-stripes', primitive: 'fin', style: paintStyle('#1f4e9a', { alpha: 0.9, width: 7, softness: 0.35, seed: 29 }),
      gestures: [-12, 0, 12].map((d) => { const c = centreOf('fin'); return along([c[0] + d - 10, c[1] - 26], [c[0] + d + 6, c[1] + 18], 8); }), radius: 3.5, opacity: 0.9 }),
  ];
  writeApprox('approx-airplane', built, paint, 60, (inst) => {
    keys(core, inst, 'yaw', [[0, 0, 'hold'], [8, 0], [26, 60, 'hold'], [34, 60], [52, 0, 'hold'], [59, 0, 'hold']]);
  }, '(two extremes, painted)');
}

// ---- An exotic bird whose wing is paint only (fig. 5.9) ----
{
  const C = [640, 390];
  // No inked outlines: each form is filled, its line the fill's own colour.
  const part = (id, name, form, fill, place, line = fill) => ({ id, name, form, fill, place, colour: line, width: 2 });
  const objects = [
    part('tail', 'tail', { centre: [C[0] - 190, C[1] + 95], a: 120, b: 30, angle: 22, depth: 0.3 }, '#1e7f6e', { translate: [0, 0, 20] }),
    part('body', 'body', { centre: [C[0] - 20, C[1]], a: 150, b: 92, angle: -18, depth: 0.9 }, '#f08a24'),
    part('head', 'head', { centre: [C[0] + 150, C[1] - 108], a: 56, b: 52, angle: 0, depth: 1 }, '#e8452c'),
    part('crest', 'crest', { centre: [C[0] + 128, C[1] - 176], a: 42, b: 11, angle: -70, depth: 0.4 }, '#ffd23f', { translate: [0, 0, 8] }),
    part('beak', 'beak', { centre: [C[0] + 214, C[1] - 96], a: 42, b: 15, angle: 16, depth: 0.8 }, '#f7e36a', { translate: [0, 0, -6] }, '#c9a81f'),
    part('eye', 'eye', { centre: [C[0] + 166, C[1] - 118], a: 9, b: 8, angle: 0, depth: 0.5 }, '#15110d', null),
  ];
  const headForm = ellipseForm(objects[2].form);
  objects[5].place = sitOn(headForm, [C[0] + 166, C[1] - 118], 2);
  const extremes = [
    { id: 'e1', coords: [330, 0], model: { rotate: [-25, 0, 0] }, order: { eye: -300 } },
    { id: 'e2', coords: [30, 0], model: { rotate: [25, 0, -6] }, order: { eye: -300 },
      objects: { head: { rotate: [0, 0, -14] }, crest: { translate: [0, 0, 8], rotate: [0, 0, -20] }, tail: { translate: [0, 0, 20], rotate: [0, 0, 10] } } },
  ];
  const built = approxModel(core, { id: 'approx-bird', name: 'exotic bird', channels: CHANNELS, pivot: [C[0], C[1], 0], objects, extremes });
  // The wing painted on the body in the first extreme, laid out on the body's drawn ellipse (u
  // along it towards the head, v across it towards the belly): a patch of small blue coverts at
  // the shoulder, then rows of ever longer feathers swept back towards the tail, green
  // secondaries and red primaries with golden tips; a pale breast dabbed on under the head.
  const at = built.onForm('e1', 'body');
  const rand = random(9);
  const lerp = (p, q, f) => [p[0] + (q[0] - p[0]) * f, p[1] + (q[1] - p[1]) * f];
  /// `count` feathers from roots along [r0, r1] to tips along [t0, t1], each bowed a little.
  const fan = (count, r0, r1, t0, t1) => Array.from({ length: count }, (_, i) => {
    const f = i / Math.max(1, count - 1), root = lerp(r0, r1, f), tip = lerp(t0, t1, f);
    return Array.from({ length: 10 }, (_, k) => {
      const t = k / 9, [u, v] = lerp(root, tip, t);
      return at(u, v + 0.05 * Math.sin(Math.PI * t));
    });
  });
  const coverts = Array.from({ length: 40 }, () => {
    const u = 0.02 + 0.5 * rand(), v = -0.66 + 0.9 * rand() * (0.5 + 0.5 * (0.52 - u));
    return [at(u, v), at(u - 0.07, v + 0.02)];
  });
  /// Feathers taper from the root: dab k of a feather is thinner further along.
  const taper = (r) => (i, k) => r * Math.max(0.4, 1 - k / 45);
  const wing = [
    ['wing-primaries', '#d9262f', fan(12, [0.05, -0.62], [-0.25, 0.3], [-0.9, -0.3], [-0.8, 0.5]), taper(6.5)],
    ['wing-tips', '#ffd23f', fan(12, [-0.78, -0.3], [-0.7, 0.48], [-0.9, -0.3], [-0.8, 0.5]), 4.5],
    ['wing-secondaries', '#17a06b', fan(12, [0.3, -0.66], [0.0, 0.28], [-0.52, -0.5], [-0.45, 0.42]), taper(7)],
    ['wing-coverts', '#2f6fd6', coverts, 5],
  ].map(([id, colour, gestures, radius], k) => painted(built, 'e1', ['body'], { id, primitive: 'body',
    style: paintStyle(colour, { alpha: 0.92, width: 12, softness: 0.4, seed: 31 + k }), gestures, radius, opacity: 0.92,
    step: 3.5 }));
  const dabs = (n, u, v, r) => Array.from({ length: n }, () => {
    const a = rand() * 2 * Math.PI, d = r * Math.sqrt(rand());
    return [at(u + d * Math.cos(a), v + d * Math.sin(a))];
  });
  const breast = painted(built, 'e1', ['body'], { id: 'breast', primitive: 'body', style: paintStyle('#ffc46b', { alpha: 0.7, width: 12, softness: 0.7, seed: 41 }),
    gestures: dabs(90, 0.55, 0.35, 0.22), radius: 8, opacity: 0.6 });
  // Bars across the tail.
  const tailAt = built.onForm('e1', 'tail');
  const bars = [-0.7, -0.45, -0.2, 0.05, 0.3].map((u) => Array.from({ length: 7 }, (_, k) => tailAt(u + 0.04 * (k / 6), -0.8 + 1.6 * (k / 6))));
  const tailBars = painted(built, 'e1', ['tail'], { id: 'tail-bars', primitive: 'tail', style: paintStyle('#ffd23f', { alpha: 0.9, width: 7, softness: 0.4, seed: 45 }),
    gestures: bars, radius: 3.5, opacity: 0.9 });
  writeApprox('approx-bird', built, [tailBars, breast, ...wing], 60, (inst) => {
    keys(core, inst, 'yaw', [[0, -30, 'hold'], [8, -30], [26, 30, 'hold'], [34, 30], [52, -30, 'hold'], [59, -30, 'hold']]);
  }, '(wing painted on the body)');
}

// ---- The moon painted pointillist, turning (fig. 5.11) ----
{
  const C = [640, 360], R = 230;
  const objects = [{ id: 'moon', name: 'moon', form: { centre: C, a: R, b: R, angle: 0, depth: 1 }, colour: '#8a8470', fill: '#efe6c8', width: 2.5, samples: 96 }];
  const extremes = [
    { id: 'e1', coords: [0, 0], model: { rotate: [0, 0, 0] } },
    { id: 'e2', coords: [70, 0], model: { rotate: [70, 12, 0] } },
  ];
  const built = approxModel(core, { id: 'approx-moon', name: 'moon', channels: CHANNELS, pivot: [C[0], C[1], 0], objects, extremes });
  // Dabs all over the sphere (a jittered Fibonacci lattice), each coloured by where it lands:
  // the dark seas in blues and violets, the highlands in creams and ochres, craters ringed.
  const rand = random(13);
  const seas = [[-0.35, -0.4, -0.85, 0.32], [0.3, -0.35, -0.89, 0.25], [0.45, 0.05, -0.89, 0.22], [-0.6, 0.1, -0.8, 0.35], [-0.1, 0.45, -0.89, 0.2],
    [0.8, 0.2, 0.56, 0.4], [-0.5, -0.5, 0.7, 0.35]]
    .map(([x, y, z, r]) => ({ n: [x, y, z].map((v) => v / Math.hypot(x, y, z)), cos: Math.cos(r) }));
  const craters = Array.from({ length: 14 }, () => {
    const z = rand() * 2 - 1, a = rand() * 2 * Math.PI, s = Math.sqrt(1 - z * z);
    return { n: [s * Math.cos(a), s * Math.sin(a), z], r: 0.08 + 0.1 * rand() };
  });
  const palettes = {
    sea: [['#5b6f9a', 3], ['#7a6f9e', 2], ['#8ea6c8', 2], ['#c9c3d9', 1]],
    land: [['#f6eac0', 4], ['#e9c97a', 3], ['#d9a95a', 1], ['#ffffff', 2], ['#c9c3d9', 1]],
    rim: [['#ffffff', 3], ['#f6eac0', 1]],
    floor: [['#8ea6c8', 2], ['#7a6f9e', 1], ['#5b6f9a', 1]],
  };
  const pick = (palette) => {
    const total = palette.reduce((s, [, w]) => s + w, 0);
    let x = rand() * total;
    for (const [c, w] of palette) { x -= w; if (x <= 0) return c; }
    return palette[0][0];
  };
  const byColour = new Map();
  const N = 3000, golden = Math.PI * (3 - Math.sqrt(5));
  for (let i = 0; i < N; i++) {
    const z = 1 - (2 * (i + 0.5 + 0.4 * (rand() - 0.5))) / N, a = golden * i + 0.2 * (rand() - 0.5), s = Math.sqrt(1 - z * z);
    const n = [s * Math.cos(a), s * Math.sin(a), z];
    const dot = (m) => n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
    const crater = craters.find((c) => Math.acos(Math.min(1, dot(c.n))) < c.r);
    const where = crater ? (Math.acos(Math.min(1, dot(crater.n))) > 0.65 * crater.r ? 'rim' : 'floor') : seas.some((m) => dot(m.n) > m.cos) ? 'sea' : 'land';
    const colour = pick(palettes[where]);
    if (!byColour.has(colour)) byColour.set(colour, []);
    byColour.get(colour).push({ position: [C[0] + R * n[0], C[1] + R * n[1], R * n[2]], normal: n, radius: 4.5 + 2 * rand(), opacity: 0.85 + 0.15 * rand(), angle: 0 });
  }
  const paint = [...byColour.entries()].map(([colour, points], s) => paintOnSurface({ id: `dots-${colour.slice(1)}`, primitive: 'moon',
    style: paintStyle(colour, { alpha: 1, width: 12, softness: 0.25, seed: 51 + s }), object: 0, points }));
  writeApprox('approx-moon', built, paint, 60, (inst) => {
    keys(core, inst, 'yaw', [[0, 0, 'hold'], [6, 0], [28, 70, 'hold'], [34, 70], [56, 0, 'hold'], [59, 0, 'hold']]);
  }, '(pointillist, turning)');
}
