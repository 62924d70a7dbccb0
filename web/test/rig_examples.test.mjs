// The level-2 examples shipped with the app (public/examples/hand and runner, made by
// web/tools/make_rig_examples.mjs), opened and played through the wasm module as the studio
// does: they load, play, survive save -> load unchanged, and draw their parts in the order the
// bones' depths give: the bent fingers in front of the palm, behind it once the hand has turned
// (flipping where their bones pass the palm's depth, not before); the runner's far limbs behind
// the body and the near ones in front all cycle, with no order change between frames. The
// hand's parts are drawn where their bones are, the back of the hand showing once turned.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';

import { EXAMPLES } from '../src/project_files.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

const path = (name) => `${root}public/examples/${name}.inkbetween.json`;

/// Opens an example as the File menu does; returns its instance, frame count and part -> bone.
function open(name) {
  ok(core.loadProject(readFileSync(path(name), 'utf8')), name);
  const { instances } = core.sceneInfo();
  const sk = ok(core.skeleton(instances[0].modelId), `${name} has a skeleton`);
  assert.ok(sk.bones.length > 0, `${name} has bones`);
  const boneOf = Object.fromEntries(sk.bindings.map((b) => [b.partId, b.boneId]));
  return { inst: instances[0].id, frames: core.timelineInfo().frameCount, boneOf, sk };
}

/// Every frame in turn (as playback steps): the part order and each bone's depth.
function play({ inst, frames }) {
  const out = [];
  for (let f = 0; f < frames; f++) {
    core.goToFrame(f);
    core.frame();
    const depth = Object.fromEntries(ok(core.screenBones(inst)).map((b) => [b.boneId, b.depth]));
    out.push({ order: ok(core.partOrder(inst)), depth });
  }
  return out;
}

const behind = (order, a, b) => order.indexOf(a) < order.indexOf(b);

/// Between adjacent frames two parts swap only when their bones' depths say the new order.
function assertNoFlicker(frames, boneOf, name) {
  for (let f = 1; f < frames.length; f++) {
    const [was, now] = [frames[f - 1].order, frames[f].order];
    for (const a of now) for (const b of now) {
      if (a === b || !behind(now, a, b) || behind(was, a, b)) continue;
      const d = frames[f].depth;
      assert.ok(d[boneOf[a]] >= d[boneOf[b]], `${name} frame ${f}: ${a} went behind ${b} while nearer`);
    }
  }
}

for (const name of ['hand', 'runner']) {
  test(`${name}: listed in the File menu, small, and unchanged by save -> load`, () => {
    assert.ok(EXAMPLES.some((e) => e.url === `examples/${name}.inkbetween.json`));
    // The hand's fingers are jointed now (three phalanges, creases at each joint on the palm
    // side, wrinkles on the back): about twice the curves of its first drawing, 154 KB then.
    assert.ok(statSync(path(name)).size < 300_000, 'under 300 KB');
    const text = readFileSync(path(name), 'utf8');
    ok(core.loadProject(text));
    const saved = core.saveProject();
    assert.deepEqual(JSON.parse(saved), JSON.parse(text));
    ok(core.loadProject(saved));
    assert.equal(core.saveProject(), saved);
  });
}

test('hand: seven bones, every part bound, extremes drawn for the parts', () => {
  const { sk } = open('hand');
  assert.deepEqual(sk.bones.map((b) => b.name), ['forearm', 'palm', 'index', 'middle', 'ring', 'little', 'thumb']);
  assert.equal(sk.bindings.length, 7);
  const info = core.modelInfo('hand');
  assert.ok(info.extremes.length >= 4, 'front, back and bent extremes at least');
});

test('hand: the bent fingers are in front of the palm, behind it once the hand has turned', () => {
  const h = open('hand');
  const frames = play(h);
  const fingers = ['index', 'middle', 'ring', 'little'];
  for (const f of [0, 1, 2, 3]) for (const p of fingers) assert.ok(behind(frames[f].order, 'palm', p), `frame ${f}: ${p} over the palm`);
  for (const f of [h.frames - 3, h.frames - 2, h.frames - 1])
    for (const p of fingers) assert.ok(behind(frames[f].order, p, 'palm'), `frame ${f}: ${p} behind the palm`);
  assertNoFlicker(frames, h.boneOf, 'hand');
});

test('hand: each finger and the thumb flip behind the palm just after their bones pass its depth, never before', () => {
  const h = open('hand');
  const frames = play(h);
  const flips = [];
  for (const p of ['index', 'middle', 'ring', 'little', 'thumb']) {
    const deeper = frames.map(({ depth }) => depth[h.boneOf[p]] > depth[h.boneOf.palm]);
    const crossing = deeper.indexOf(true);
    const flip = frames.findIndex(({ order }) => behind(order, p, 'palm'));
    assert.ok(crossing > 0 && flip > 0, `${p} crosses during the turn`);
    assert.ok(flip >= crossing && flip <= crossing + 2, `${p}: depth crosses at frame ${crossing}, order flips at ${flip}`);
    assert.ok(frames.slice(flip).every(({ order }) => behind(order, p, 'palm')), `${p} stays behind`);
    flips.push(flip);
  }
  // The hand turns its little-finger side away first: the flips are spread over the turn.
  assert.ok(Math.max(...flips) - Math.min(...flips) >= 4, `flips at ${flips}`);
});

/// The curves the camera shows at frame f: id -> {box: [x0, y0, x1, y1], opacity}.
function shownCurves(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = {};
  for (let i = 0, p; (p = core.drawingPath(i)); i++) {
    const xs = p.points.filter((_, k) => k % 2 === 0), ys = p.points.filter((_, k) => k % 2 === 1);
    out[p.id] = { box: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)], opacity: p.opacity };
  }
  return out;
}

const shows = (curves, id) => (curves[id]?.opacity ?? 0) > 0.9;
const hidden = (curves, id) => (curves[id]?.opacity ?? 0) < 0.05;
const inside = ([x, y], [x0, y0, x1, y1], margin) => x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;

test('hand: the palm shows first, the back of the hand (knuckles, nails, watch) once turned, each on the palm and forearm', () => {
  const h = open('hand');
  const back = ['knuckles', 'watch', ...['index', 'middle', 'ring', 'little'].map((n) => `nail-${n}`)];
  for (const f of [0, 1, 2]) {
    const c = shownCurves(f);
    assert.ok(shows(c, 'palm-crease'), `frame ${f}: the palm's crease shows`);
    for (const id of back) assert.ok(hidden(c, id), `frame ${f}: ${id} hidden`);
  }
  for (const f of [h.frames - 3, h.frames - 2, h.frames - 1]) {
    const c = shownCurves(f);
    assert.ok(hidden(c, 'palm-crease'), `frame ${f}: the palm's crease hidden`);
    for (const id of back) assert.ok(shows(c, id), `frame ${f}: ${id} shows`);
    // Drawn in place: the back view lies on the palm it belongs to, not off the paper.
    const [kx0, ky0, kx1, ky1] = c.knuckles.box;
    assert.ok(inside([kx0, ky0], c.palm.box, 2) && inside([kx1, ky1], c.palm.box, 2), `frame ${f}: knuckles on the palm`);
    assert.ok(inside(c.watch.box.slice(0, 2), c.forearm.box, 2) && inside(c.watch.box.slice(2), c.forearm.box, 2),
      `frame ${f}: the watch on the forearm`);
  }
});

test('hand: at every frame each part is drawn around its bone head on the screen', () => {
  const h = open('hand');
  const outline = { forearm: 'forearm', palm: 'palm', thumb: 'finger-thumb' };
  for (let f = 0; f < h.frames; f++) {
    const c = shownCurves(f);
    const heads = Object.fromEntries(ok(core.screenBones(h.inst)).map((b) => [b.boneId, b.head]));
    for (const [part, bone] of Object.entries(h.boneOf)) {
      const id = outline[part] ?? `finger-${part}`;
      assert.ok(c[id], `frame ${f}: ${id} drawn`);
      assert.ok(inside(heads[bone], c[id].box, 10), `frame ${f}: ${part}'s head ${heads[bone]} within ${c[id].box}`);
    }
  }
});

test('runner: far limbs behind the torso and near ones in front at every frame, one order all cycle', () => {
  const r = open('runner');
  const frames = play(r);
  const far = ['far-upper-arm', 'far-forearm', 'far-thigh', 'far-shin'];
  const near = ['near-upper-arm', 'near-forearm', 'near-thigh', 'near-shin'];
  frames.forEach(({ order }, f) => {
    for (const p of far) assert.ok(behind(order, p, 'torso'), `frame ${f}: ${p} behind the torso`);
    for (const p of near) assert.ok(behind(order, 'torso', p), `frame ${f}: ${p} in front of the torso`);
    assert.deepEqual(order, frames[0].order, `frame ${f}: the same order as frame 0`);
  });
  assertNoFlicker(frames, r.boneOf, 'runner');
});

test('runner: the limbs really swing (the stride moves the near foot by tens of px)', () => {
  const r = open('runner');
  const foot = (f) => {
    core.goToFrame(f);
    core.frame();
    return ok(core.screenBones(r.inst)).find((b) => b.boneId === r.boneOf['near-shin']).tail;
  };
  const xs = [0, 4, 8, 12].map((f) => foot(f)[0]);
  assert.ok(Math.max(...xs) - Math.min(...xs) > 40, `near foot x over the stride: ${xs}`);
});
