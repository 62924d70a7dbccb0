// Regenerates the level-2 examples in public/examples/ through the wasm core (after building
// the app module): `node web/tools/make_rig_examples.mjs`.
// - hand: a hand held up, palm to the viewer, turning over (the forearm twists about its own
//   axis, bone pitch 0 -> -180) while the fingers bend towards the palm (finger bones' yaw);
//   the fingers pass in front of the palm while bent towards the viewer, behind it once turned;
// - runner: a figure in profile running on the spot, far arm and leg a bone's depth behind the
//   torso, near ones in front, every limb swung in the picture plane.
// Every curve is drawn with synthetic pen samples (rig_drawing.mjs) along the silhouette of a
// simple solid seen as the part's bone sees it; the skeleton, bindings, extremes drawn for
// parts and pose keys are written in format 4, then the project goes through the App's load
// and save (so the file is exactly what the studio writes).
import { writeFileSync } from 'node:fs';

import { loadCore, root } from '../test/support/load_core.mjs';
import { drawCurve, ellipse3d, faces, rollQuat, stadium, viewAt } from './rig_drawing.mjs';
import { ellipsoid, hull, outline, startAt, unionField } from './silhouette.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);
const INK = '#3a2a22', SKIN = '#f4d3b8', SHADE = '#e2b597';
// An extreme drawn for a part is drawn in place, as the animator draws it after "New extreme from
// bone": the part turned about its own bone's head, which stays where the front drawing has it
// (docs/skeletons.md, placement). The front, a whole-model extreme, needs no turn.
// A long lens (far camera, zoom 20: the z = 0 plane still at scale 1) so that every bone is seen
// nearly head-on, as the extremes are drawn. The runner's looks straight ahead from the paper's
// corner. The hand's stands 990 px right of it, turned 2.8 degrees back towards the paper (pictured
// where it lies, within 0.5 px), and the hand is placed 290 px right (and 100 up) in the middle
// of the shot, so it is seen from a hair to its right: parts facing the
// viewer at yaw +0.7..1, never just below 360, where a blend of the extremes drawn for yaw 0..180
// only gives the back view.
const CAMERA = { position: [0, 0, -20000], orientation: [0, 0, 0], zoom: 20 };
const HAND_CAMERA = { position: [990, 0, -20000], orientation: [-2.834, 0, 0], zoom: 20 };
const HAND_PLACE = [290, -100, 0];  // the instance, so that the hand stands in the middle of the shot
const CHANNELS = [
  { id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
  { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 },
];

// ---- The hand (model px; the palm faces the viewer, fingers up, thumb on the viewer's right) ----
const ELBOW = [350, 640, 0], WRIST = [350, 448, 0], KNUCKLE_Y = 352;
const FINGERS = [  // x offset of the knuckle from the hand's axis, length, radius at the knuckle
  { name: 'index', dx: 29, length: 74, radius: 10.5 }, { name: 'middle', dx: 9, length: 82, radius: 11 },
  { name: 'ring', dx: -11, length: 76, radius: 10.5 }, { name: 'little', dx: -29, length: 60, radius: 9 },
];
const THUMB = { head: [386, 424, -8], angle: -42, length: 58 };  // angle: world roll of the bone

/// The outline of a chain of tapered phalanges seen in view `v`: each phalanx is the solid
/// between two balls (joint to joint), their union traced with the joints' bumps, starting at
/// the far end's tip.
function digitOutline(v, joints, radii) {
  const pieces = [];
  for (let k = 0; k + 1 < joints.length; k++) {
    pieces.push(hull([...ellipsoid(joints[k], [radii[k], radii[k], radii[k]], 16), ...ellipsoid(joints[k + 1], [radii[k + 1], radii[k + 1], radii[k + 1]], 16)]
      .map((p) => v.project(p).slice(0, 2))));
  }
  const all = pieces.flat();
  const box = [Math.min(...all.map((p) => p[0])), Math.min(...all.map((p) => p[1])), Math.max(...all.map((p) => p[0])), Math.max(...all.map((p) => p[1]))];
  const tip = joints.at(-1), before = joints.at(-2);
  const beyond = tip.map((t, i) => t + (t - before[i]) * 2);
  return startAt(outline(unionField(pieces, 3), box, 1), v.project(beyond), { spacing: 2 });
}

/// A line across a digit at `at` (world), on the side of normal `n`, `r` to either side.
const across = (at, dir, n, r) => {
  const side = [dir[1] * n[2] - dir[2] * n[1], dir[2] * n[0] - dir[0] * n[2], dir[0] * n[1] - dir[1] * n[0]];
  return Array.from({ length: 7 }, (_, i) => {
    const t = (i / 6 - 0.5) * 1.5;
    return at.map((a, k) => a + side[k] * r * t + n[k] * r * Math.sqrt(Math.max(0, 1 - t * t * 0.8)));
  });
};

/// Part -> { head (world, rest), curves(view) -> [{id, points, closed, colour, fill, width, visible}] }.
function handParts() {
  const palmPlate = () => {
    const plate = [];
    for (const z of [-13, 13]) for (let i = 0; i < 28; i++) {
      const t = (2 * Math.PI * i) / 28, [cx, cy] = [Math.cos(t), Math.sin(t)];
      // Wider at the knuckles than at the wrist; the ball of the thumb swells its lower right.
      const half = 40 - 7 * Math.max(0, cy) + (cx > 0 && cy > 0 ? 9 * Math.sin(Math.PI * cy) : 0);
      plate.push([350 + half * Math.sign(cx) * Math.abs(cx) ** 0.45, 398 + 50 * Math.sign(cy) * Math.abs(cy) ** 0.45, z * (1 - 0.35 * cy * cy)]);
    }
    return plate;
  };
  const parts = {
    forearm: {
      head: ELBOW,
      curves: (v) => [
        { id: 'forearm', points: startAt(hull([...ellipsoid(ELBOW, [31, 31, 26], 20), ...ellipsoid(WRIST, [25, 25, 18], 20)]
          .map((p) => v.project(p).slice(0, 2))), v.project([350, 700, 0])), fill: SHADE, width: 3.5 },
        { id: 'watch', points: ellipse3d([350, 480, 20], [14, 0, 0], [0, 10, 0]).map(v.project), fill: '#8fb3d9', width: 2.5,
          visible: faces(v, [0, 0, 1]) },
      ],
    },
    palm: {
      head: WRIST,
      curves: (v) => [
        { id: 'palm', points: startAt(hull(palmPlate().map((p) => v.project(p).slice(0, 2))), v.project([350, 470, 0])), fill: SKIN, width: 3.5 },
        { id: 'palm-crease', points: [[378, 374, -13], [358, 392, -13], [344, 416, -12], [342, 434, -10]].map(v.project), closed: false,
          width: 2, visible: faces(v, [0, 0, -1]) },
        { id: 'heart-line', points: [[314, 372, -13], [334, 378, -13], [356, 376, -13], [374, 366, -13]].map(v.project), closed: false,
          width: 1.8, visible: faces(v, [0, 0, -1]) },
        { id: 'knuckles', points: [[318, 360, 12], [328, 354, 13], [338, 360, 13], [348, 353, 13], [358, 360, 13], [368, 354, 13], [380, 361, 12]]
          .map(v.project), closed: false, width: 2, visible: faces(v, [0, 0, 1]) },
      ],
    },
  };
  // A digit: three phalanges (two for the thumb) tapering to the tip, creases across the palm
  // side at each joint, a knuckle wrinkle on the back, the nail on the last phalanx.
  const digit = (name, head, dir, length, radius, split) => ({
    head,
    curves: (v) => {
      let at = 0;
      const joints = [head, ...split.map((f) => { at += f * length; return head.map((h, i) => h + dir[i] * at); })];
      const radii = joints.map((_, k) => radius * (1 - 0.28 * (k / (joints.length - 1))));
      const tip = joints.at(-1), rTip = radii.at(-1);
      const nailAt = tip.map((h, i) => h - dir[i] * (rTip * 1.3) + (i === 2 ? rTip * 0.9 : 0));
      const side = [-dir[1], dir[0], 0];
      const out = [
        { id: `finger-${name}`, points: digitOutline(v, joints, radii), fill: SKIN, width: 3 },
        { id: `nail-${name}`, points: ellipse3d(nailAt, side.map((c) => c * rTip * 0.62), dir.map((c) => c * rTip * 0.95), 14).map(v.project),
          fill: '#fbe7da', width: 2, visible: faces(v, [0, 0, 1]) },
      ];
      joints.slice(1, -1).forEach((j, k) => {
        out.push({ id: `crease-${name}-${k + 1}`, points: across(j, dir, [0, 0, -1], radii[k + 1]).map(v.project), closed: false, width: 1.6,
          visible: faces(v, [0, 0, -1]) });
        out.push({ id: `wrinkle-${name}-${k + 1}`, points: across(j, dir, [0, 0, 1], radii[k + 1] * 0.7).map(v.project), closed: false, width: 1.4,
          visible: faces(v, [0, 0, 1]) });
      });
      return out;
    },
  });
  for (const f of FINGERS) parts[f.name] = digit(f.name, [350 + f.dx, KNUCKLE_Y, 0], [0, -1, 0], f.length, f.radius, [0.46, 0.3, 0.24]);
  const a = (THUMB.angle * Math.PI) / 180;
  parts.thumb = digit('thumb', THUMB.head, [Math.cos(a), Math.sin(a), 0], THUMB.length, 11.5, [0.55, 0.45]);
  return parts;
}

/// Strokes of the listed parts drawn at `coords`; with `copyOf`, the others copied from it
/// without their pen samples (an extreme drawn for some parts holds every curve of the model;
/// the others are not used there).
function drawExtreme(parts, listed, [yaw, pitch], copyOf) {
  const out = [];
  for (const [id, part] of Object.entries(parts)) {
    if (!listed.includes(id)) {
      out.push(...copyOf.filter((s) => part.ids.includes(s.id)).map(({ samples, ...rest }) => rest));
      continue;
    }
    const view = viewAt(yaw, pitch, part.head);
    for (const c of part.curves(view)) out.push(drawCurve(core, { colour: INK, closed: true, ...c }));
  }
  return out;
}

/// A model of bound parts: one whole-model extreme at rest (the front), then extremes drawn
/// for parts: [{id, coords, parts}].
function riggedModel(id, parts, partExtremes, skeleton) {
  const front = drawExtreme(parts, Object.keys(parts), [0, 0]);
  for (const p of Object.values(parts)) p.ids = p.curves(viewAt(0, 0, p.head)).map((c) => c.id);
  const extremes = [{ id: 'front', coords: [0, 0], curves: front }];
  for (const e of partExtremes) {
    extremes.push({ id: e.id, coords: e.coords, curves: drawExtreme(parts, e.parts, e.coords, front),
      partCoords: e.parts.map((part) => ({ part, coords: e.coords })) });
  }
  return {
    id, name: id, blend: 'linear', channels: CHANNELS, skeleton,
    parts: Object.entries(parts).map(([pid, p]) => ({ id: pid, name: pid, curves: p.ids })),
    extremes,
  };
}

const bone = (id, name, parent, head, rollDeg, length) =>
  ({ id, name, ...(parent ? { parent } : {}), head, rest: rollQuat(rollDeg), length });

function handProject() {
  const parts = handParts();
  const fingerBones = FINGERS.map((f, i) => bone(`b${3 + i}`, f.name, 'b2', [WRIST[1] - KNUCKLE_Y, f.dx, 0], 0, f.length));
  const bones = [
    bone('b1', 'forearm', '', ELBOW, -90, ELBOW[1] - WRIST[1]),
    bone('b2', 'palm', 'b1', [ELBOW[1] - WRIST[1], 0, 0], 0, WRIST[1] - KNUCKLE_Y),
    ...fingerBones,
    // In the palm's frame (+x up the hand, +y to the viewer's right): the thumb's head and its turn.
    bone('b7', 'thumb', 'b2', [WRIST[1] - THUMB.head[1], THUMB.head[0] - WRIST[0], THUMB.head[2]], THUMB.angle + 90, THUMB.length),
  ];
  const bindings = [['forearm', 'b1'], ['palm', 'b2'], ...FINGERS.map((f, i) => [f.name, `b${3 + i}`]), ['thumb', 'b7']]
    .map(([part, b]) => ({ part, bone: b }));
  const all = Object.keys(parts), fingers = FINGERS.map((f) => f.name);
  // The forearm turns the hand about the vertical (yaw 0 -> 90 -> 180 as its bone sees it); the
  // bent fingers are seen from above on the palm side (pitch +) and from below once turned.
  const model = riggedModel('hand', parts, [
    { id: 'front-parts', coords: [0, 0], parts: all },
    { id: 'edge', coords: [90, 0], parts: all },
    { id: 'back', coords: [180, 0], parts: all },
    { id: 'bent', coords: [0, 70], parts: fingers },
    { id: 'bent-edge', coords: [90, 70], parts: fingers },
    { id: 'bent-edge-away', coords: [90, -70], parts: fingers },
    { id: 'bent-back', coords: [180, -70], parts: fingers },
  ], { bones, bindings });
  const tracks = [
    { object: 'i1', property: 'bone:b1.pitch', keys: [[0, 0, 'hold'], [6, 0, 'ease'], [40, -180, 'hold'], [47, -180]] },
    ...FINGERS.map((f, i) => ({ object: 'i1', property: `bone:b${3 + i}.yaw`,
      // Nearly straight until the turn is under way, then each finger curls further than the
      // one before it (a fan, not one slab, when the hand is edge-on).
      keys: [[0, 12 + 2 * i, 'ease'], [12, 18 + 3 * i, 'ease'], [34 + 2 * i, 58 + 9 * i, 'hold'], [47, 58 + 9 * i]] })),
  ];
  return project('hand', model, tracks, 48, HAND_CAMERA, HAND_PLACE);
}

function project(name, model, tracks, frameCount, camera = CAMERA, position = [0, 0, 0]) {
  return {
    format: 'inkbetween', version: 4, name, paper: [1, 1, 1, 1], nextId: 1000,
    sampleLayout: ['x', 'y', 'pressure', 'tiltX', 'tiltY', 'timeMs'], strokes: [], models: [model],
    scene: { instances: [{ id: 'i1', model: model.id, position, orientation: [0, 0, 0], channels: {} }],
      camera },
    timeline: { fps: 24, frameCount, tracks: tracks.map((t) => ({ ...t,
      keys: t.keys.map(([frame, value, interpolation = 'linear']) => ({ frame, value, interpolation })) })) },
  };
}

// ---- The runner (profile, facing right; z: far limbs +, near -) ----
const HIP = [350, 420, 0], NECK_LEN = 110, UPPER = 58, LOWER = 54, THIGH = 70, SHIN = 66;
function runnerProject() {
  const shoulder = [HIP[0], HIP[1] - NECK_LEN + 12];
  const b = [
    bone('b1', 'torso', '', HIP, -90, NECK_LEN),
    bone('b2', 'head', 'b1', [NECK_LEN, 0, 0], 0, 44),
  ];
  const parts = {};
  const limb = (side, z, colour) => {
    const n = b.length;
    b.push(bone(`b${n + 1}`, `${side} upper arm`, 'b1', [NECK_LEN - 12, 0, z], 180, UPPER),
      bone(`b${n + 2}`, `${side} forearm`, `b${n + 1}`, [UPPER, 0, 0], 0, LOWER),
      bone(`b${n + 3}`, `${side} thigh`, 'b1', [0, 0, z], 180, THIGH),
      bone(`b${n + 4}`, `${side} shin`, `b${n + 3}`, [THIGH, 0, 0], 0, SHIN));
    const seg = (pid, bn, top, len, r) => {
      parts[pid] = { head: [top[0], top[1], z], bone: `b${bn}`,
        curves: () => [{ id: pid, points: stadium(top, [top[0], top[1] + len], r), fill: colour, width: 3 }] };
    };
    seg(`${side}-upper-arm`, n + 1, shoulder, UPPER, 10);
    seg(`${side}-forearm`, n + 2, [shoulder[0], shoulder[1] + UPPER], LOWER, 9);
    seg(`${side}-thigh`, n + 3, [HIP[0], HIP[1]], THIGH, 13);
    seg(`${side}-shin`, n + 4, [HIP[0], HIP[1] + THIGH], SHIN, 11);
  };
  limb('far', 24, '#7d8fb8');
  parts.torso = { head: HIP, bone: 'b1', curves: () => [{ id: 'torso', points: stadium([350, 310], [350, 415], 24), fill: '#e8664f', width: 3.5 }] };
  parts.head = { head: [350, 310, 0], bone: 'b2', curves: () => [
    { id: 'head', points: ellipse3d([352, 272, 0], [24, 0, 0], [0, 28, 0], 24), fill: SKIN, width: 3.5 },
    { id: 'eye', points: ellipse3d([366, 266, 0], [3, 0, 0], [0, 4, 0], 8), fill: INK, width: 1.5 },
  ] };
  limb('near', -24, '#a9bde6');
  const model = riggedModel('runner', parts, [], { bones: b, bindings: Object.entries(parts).map(([part, p]) => ({ part, bone: p.bone })) });
  // A stride of 16 frames (the key at 16 repeats frame 0, so playback loops smoothly): legs and arms swing opposite, the elbows stay bent, the
  // knee folds as the leg swings through.
  const cycle = (id, values) => ({ object: 'i1', property: `bone:${id}.roll`,
    keys: [...values.map((v, k) => [k * 4, v, 'ease']), [16, values[0], 'ease']] });
  const near = (k) => `b${7 + k}`, far = (k) => `b${3 + k}`;
  const tracks = [
    cycle('b1', [12, 10, 12, 10]),
    cycle(near(0), [40, 0, -40, 0]), cycle(far(0), [-40, 0, 40, 0]),
    cycle(near(1), [-80, -60, -80, -60]), cycle(far(1), [-80, -60, -80, -60]),
    cycle(near(2), [-35, 0, 35, 5]), cycle(far(2), [35, 5, -35, 0]),
    cycle(near(3), [15, 25, 30, 90]), cycle(far(3), [30, 90, 15, 25]),
    { object: 'i1', property: 'position.y', keys: [[0, 0, 'ease'], [4, -10, 'ease'], [8, 0, 'ease'], [12, -10, 'ease'], [16, 0, 'ease']] },
  ];
  return project('runner', model, tracks, 16);
}

function write(p) {
  const loaded = core.loadProject(JSON.stringify(p));
  if (!loaded.ok) throw new Error(`${p.name}: ${loaded.error}`);
  const saved = core.saveProject();
  const out = `${root}public/examples/${p.name}.inkbetween.json`;
  writeFileSync(out, `${saved}\n`);
  const again = core.loadProject(saved);
  const m = JSON.parse(saved).models[0];
  console.log(`wrote ${out}: ${saved.length} bytes, ${m.skeleton?.bones.length} bones, ${m.extremes.length} extremes, ` +
    `loads back: ${again.ok}, save -> load -> save unchanged: ${core.saveProject() === saved}`);
}

write(handProject());
write(runnerProject());
