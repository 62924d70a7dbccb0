// The examples of the File menu, opened and played through the wasm module as the studio does
// (web/tools/make_*_example.mjs made them): each is in the current file format and unchanged by
// save -> load, pressing play shows a drawing at every frame, the frames differ along the
// timeline, and everything shown stays inside the camera's frame. Then what an animator would
// check: the head's profile has the nose out past the face and the ear at mid-head, the far eye
// gone; the ball squashes on the floor, stretches in the fall and slows at the top of each
// bounce; the airplane is seen from both sides and grows as it passes near the camera.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { EXAMPLES } from '../src/project_files.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

const text = (name) => readFileSync(`${root}public/examples/${name}.inkbetween.json`, 'utf8');
const FIELD = [0, 0, 1280, 720];  // the camera's frame in picture px (1280 x 720 output)

/// The curves the camera shows at frame f: id -> {box, opacity, points}.
function shownAt(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = {};
  for (let i = 0, p; (p = core.drawingPath(i)); i++) {
    const xs = p.points.filter((_, k) => k % 2 === 0), ys = p.points.filter((_, k) => k % 2 === 1);
    out[p.id] = { box: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)], opacity: p.opacity, points: p.points };
  }
  return out;
}
const boxOf = (curves) => Object.values(curves).reduce((b, c) => [Math.min(b[0], c.box[0]), Math.min(b[1], c.box[1]),
  Math.max(b[2], c.box[2]), Math.max(b[3], c.box[3])], [Infinity, Infinity, -Infinity, -Infinity]);
const size = (b) => [b[2] - b[0], b[3] - b[1]];
const shows = (c, id) => (c[id]?.opacity ?? 0) > 0.9;
const gone = (c, id) => (c[id]?.opacity ?? 0) < 0.05;

const NAMES = ['bouncing-ball', 'head', 'airplane', 'hand', 'runner', 'house'];

for (const name of NAMES) {
  test(`${name}: listed, current format, unchanged by save -> load`, () => {
    assert.ok(EXAMPLES.some((e) => e.url === `examples/${name}.inkbetween.json`), 'in the File menu');
    core.newProject();
    const current = JSON.parse(core.saveProject()).version;
    const file = text(name);
    ok(core.loadProject(file), name);
    const saved = core.saveProject();
    assert.equal(JSON.parse(file).version, current, `${name} is in format ${current}`);
    assert.deepEqual(JSON.parse(saved), JSON.parse(file));
    ok(core.loadProject(saved));
    assert.equal(core.saveProject(), saved);
  });

  test(`${name}: plays (a drawing at every frame, the frames differ) inside the camera's frame`, () => {
    ok(core.loadProject(text(name)));
    const frames = core.timelineInfo().frameCount;
    assert.ok(core.sceneInfo().instances.length > 0, 'has a scene');
    // Press play: the playhead moves with the clock and the paper shows the animation.
    core.goToFrame(0);
    core.play(0);
    core.tick(1000);
    core.frame();
    assert.ok(core.playing(), 'playing');
    assert.ok(core.currentFrame() > 0, `a second later the playhead moved (frame ${core.currentFrame()})`);
    assert.ok(core.drawingPath(0), 'the paper shows a drawing while playing');
    core.pause();
    let changed = 0, previous = '';
    for (let f = 0; f < frames; f++) {
      const c = shownAt(f);
      assert.ok(Object.keys(c).length > 0, `frame ${f}: something is drawn`);
      const b = boxOf(c);
      assert.ok(b[0] >= FIELD[0] && b[1] >= FIELD[1] && b[2] <= FIELD[2] && b[3] <= FIELD[3],
        `frame ${f}: the drawing ${b.map(Math.round)} lies inside the camera's frame`);
      const key = JSON.stringify(Object.values(c).map((p) => p.points.slice(0, 8).map(Math.round)));
      if (key !== previous) changed++;
      previous = key;
    }
    // Held poses are allowed, but most frames move.
    assert.ok(changed > frames * 0.6, `${changed} of ${frames} frames differ from the one before`);
  });
}

test('head: the front is symmetric; the profile has the nose out past the face, the ear at mid-head, the far eye and ear gone', () => {
  ok(core.loadProject(text('head')));
  const front = shownAt(0);
  const [fx0, , fx1] = front.head.box;
  const mid = (fx0 + fx1) / 2;
  const noseFront = front.nose.box;
  assert.ok(Math.abs((noseFront[0] + noseFront[2]) / 2 - mid) < 12, 'front: the nose on the middle line');
  for (const ear of ['ear-left', 'ear-right']) {
    assert.ok(shows(front, ear), `front: ${ear} shows`);
    const [ex0, , ex1] = front[ear].box;
    assert.ok(ex1 > fx1 || ex0 < fx0, `front: ${ear} stands out at the side of the head`);
  }
  assert.ok(shows(front, 'eye-left') && shows(front, 'eye-right'), 'front: both eyes');

  const profile = shownAt(18);  // held at Y 90
  const pts = profile.head.points;
  const xs = pts.filter((_, k) => k % 2 === 0), ys = pts.filter((_, k) => k % 2 === 1);
  const [px0, py0, px1, py1] = profile.head.box;
  const frontAt = (y0, y1) => Math.max(...xs.filter((_, i) => ys[i] >= y0 && ys[i] <= y1));
  const eyeBox = profile['eye-right'].box;
  const browFront = frontAt(eyeBox[1] - 5, eyeBox[3] + 5);
  // The nose is the front of the outline, out past the face at the eye's height.
  assert.equal(px1, frontAt(py0, py1));
  assert.ok(px1 - browFront > 15, `profile: the nose ${Math.round(px1)} is out past the face at the eye ${Math.round(browFront)}`);
  assert.ok(px1 - px0 > (fx1 - fx0) * 1.1, 'profile: the head is deeper than it is wide (the back of the skull)');
  assert.ok(shows(profile, 'ear-right'), 'profile: the near ear shows');
  const ear = profile['ear-right'].box;
  const earMid = (ear[0] + ear[2]) / 2;
  assert.ok(earMid > px0 + 0.3 * (px1 - px0) && earMid < px0 + 0.6 * (px1 - px0), `profile: the ear ${Math.round(earMid)} at mid-head (${Math.round(px0)}..${Math.round(px1)})`);
  assert.ok(size(ear)[1] > 1.6 * size(ear)[0], 'profile: the ear stands upright (taller than wide), no slash');
  for (const id of ['eye-left', 'iris-left', 'ear-left']) assert.ok(gone(profile, id), `profile: the far ${id} is hidden`);
  assert.ok(shows(profile, 'eye-right'), 'profile: the near eye shows');
  // The other profile mirrors it: the nose is the outline's left end.
  const other = shownAt(56);
  const ox = other.head.points.filter((_, k) => k % 2 === 0);
  assert.ok(Math.abs(Math.min(...ox) - (2 * mid - px1)) < 6, 'the other profile faces the other way');
  assert.ok(gone(other, 'eye-right') && shows(other, 'eye-left'));
});

test('bouncing ball: round at the top, stretched in the fall, squashed on the floor, slow at the top, lower each bounce', () => {
  ok(core.loadProject(text('bouncing-ball')));
  const ball = core.sceneInfo().instances.find((i) => i.modelId === 'ball').id;
  const y = (f) => ok(core.propertyValue(ball, 'position.y')) && (core.goToFrame(f), ok(core.propertyValue(ball, 'position.y')));
  const frames = core.timelineInfo().frameCount;
  const ys = Array.from({ length: frames }, (_, f) => y(f));
  const floor = Math.max(...ys);
  const contacts = ys.map((v, f) => (v === floor && ys[f - 1] < floor ? f : -1)).filter((f) => f > 0);
  assert.ok(contacts.length >= 4, `bounces: contacts at ${contacts}`);
  const tops = [];
  for (let k = 0; k + 1 < contacts.length; k++) {
    const between = ys.slice(contacts[k], contacts[k + 1]);
    tops.push(contacts[k] + between.indexOf(Math.min(...between)));
  }
  const heights = tops.map((f) => floor - ys[f]);
  heights.forEach((h, k) => k && assert.ok(h < heights[k - 1], `bounce ${k} lower than the one before: ${heights}`));
  const shape = (f) => size(shownAt(f).ball.box);
  const round = shape(0);
  assert.ok(Math.abs(round[0] / round[1] - 1) < 0.06, `round at the top: ${round}`);
  for (const c of contacts.slice(0, 3)) {
    const [w, h] = shape(c);
    assert.ok(w > 1.5 * h, `frame ${c}: squashed on the floor, ${Math.round(w)} x ${Math.round(h)}`);
    assert.ok(Math.abs(shownAt(c).ball.box[3] - floor) < 3, `frame ${c}: it touches the floor`);
    const [sw, sh] = shape(c - 1);
    assert.ok(sh > 1.2 * sw, `frame ${c - 1}: stretched in the fall, ${Math.round(sw)} x ${Math.round(sh)}`);
  }
  // Slow in and out at the top, fastest at the floor (gravity's parabola).
  for (const t of tops.slice(0, 3)) {
    const atTop = Math.abs(ys[t + 1] - ys[t]), nearFloor = Math.abs(ys[contacts.find((c) => c > t)] - ys[contacts.find((c) => c > t) - 1]);
    assert.ok(atTop < nearFloor / 4, `top at ${t}: moves ${atTop.toFixed(1)} px then, ${nearFloor.toFixed(1)} px before the floor`);
  }
});

test('airplane: eight views round; over the circuit it is seen from both sides, from the front and behind, larger when near', () => {
  ok(core.loadProject(text('airplane')));
  const m = core.modelInfo(core.models()[0].id);
  assert.deepEqual(m.extremes.map((e) => e.coords[0]).sort((a, b) => a - b), [0, 45, 90, 135, 180, 225, 270, 315]);
  const frames = core.timelineInfo().frameCount;
  const seen = { left: 0, right: 0 };
  const widths = [];
  for (let f = 0; f < frames; f++) {
    const c = shownAt(f);
    if (shows(c, 'roundel-left')) seen.left++;
    if (shows(c, 'roundel-right')) seen.right++;
    widths.push(size(c.fuselage.box)[0] + size(c.fuselage.box)[1]);
  }
  assert.ok(seen.left > 8 && seen.right > 8, `both sides shown: ${JSON.stringify(seen)}`);
  assert.ok(Math.max(...widths) > 1.3 * Math.min(...widths), 'nearer is larger');
  // Side on at the start (nose to the right, long and low); nose or tail on at the quarter turns.
  const side = size(shownAt(0).fuselage.box), turned = size(shownAt(24).fuselage.box);
  assert.ok(side[0] > 2.5 * side[1], `side view: ${side.map(Math.round)}`);
  assert.ok(turned[0] < 0.6 * side[0], `tail-on: ${turned.map(Math.round)}`);
  const noseAt0 = shownAt(0).spinner.box[0], tailAt0 = shownAt(0).fin.box[2];
  assert.ok(noseAt0 > tailAt0, 'flies nose first, to the right');
});

test('hand: fingers taper to the tip and are jointed (creases on the palm side, wrinkles and nails on the back once turned)', () => {
  ok(core.loadProject(text('hand')));
  const front = shownAt(0);
  for (const name of ['index', 'middle', 'ring', 'little']) {
    const p = front[`finger-${name}`].points;
    const xs = p.filter((_, k) => k % 2 === 0), ys = p.filter((_, k) => k % 2 === 1);
    const [top, bottom] = [Math.min(...ys), Math.max(...ys)];
    const widthAt = (y) => { const near = xs.filter((_, i) => Math.abs(ys[i] - y) < 4); return Math.max(...near) - Math.min(...near); };
    const tip = widthAt(top + 0.15 * (bottom - top)), base = widthAt(top + 0.85 * (bottom - top));
    assert.ok(tip < 0.85 * base, `front: ${name} tapers (${tip.toFixed(1)} px near the tip, ${base.toFixed(1)} at the knuckle)`);
    assert.ok(bottom - top > 2.5 * base, `front: ${name} is long and thin, not a capsule (${(bottom - top).toFixed(0)} x ${base.toFixed(0)})`);
    for (const k of [1, 2]) assert.ok(shows(front, `crease-${name}-${k}`), `front: ${name}'s crease ${k} shows`);
    assert.ok(gone(front, `nail-${name}`), `front: ${name}'s nail is on the back`);
  }
  const back = shownAt(47);
  for (const name of ['index', 'middle', 'ring', 'little']) {
    assert.ok(shows(back, `nail-${name}`) && shows(back, `wrinkle-${name}-1`), `back: ${name}'s nail and wrinkle show`);
    assert.ok(gone(back, `crease-${name}-1`), `back: ${name}'s crease is on the palm side`);
  }
});
