// The approximate-3D examples of the File menu (web/tools/make_approx_examples.mjs made them),
// opened through the wasm module as the studio opens them: each is listed, small, in the
// current format and unchanged by save -> load; its objects, poses, paint and silhouettes are
// sound; its frames draw the paint as dabs placed by the core from the particles. Then what each
// example is for: the head's beard stays under the nose and the moustache between nose and
// mouth in all three extremes (fig. 5.5), the bird's wing is paint on the body with no curve of
// its own (fig. 5.9), the moon is many small dabs of many colours that turn with it (fig. 5.11).
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';
import { checkShippedExample } from './support/shipped_example.mjs';

let core;
before(async () => { core = await loadCore(); core.resize(1000, 700, 1); });

export const APPROX_EXAMPLES = ['approx-head', 'approx-airplane', 'approx-bird', 'approx-moon'];
const path = (name) => `${root}public/examples/${name}.inkbetween.json`;
const file = (name) => JSON.parse(readFileSync(path(name), 'utf8'));
const open = (name) => ok(core.loadProject(readFileSync(path(name), 'utf8')), name);

/// What the camera draws at frame f: [{id, points, box, dabs: [{x, y, radius, opacity}]}].
function drawnAt(f) {
  core.setCameraView(true);
  core.goToFrame(f);
  core.frame();
  const out = [];
  for (let i = 0, p; (p = core.drawingPath(i)); i++) {
    const d = core.shownDabs(i), dabs = [];
    for (let k = 0; k + 5 < d.length; k += 6) dabs.push({ x: d[k], y: d[k + 1], radius: d[k + 2], opacity: d[k + 3] });
    const xs = p.points.filter((_, k) => k % 2 === 0), ys = p.points.filter((_, k) => k % 2 === 1);
    out.push({ id: p.id, points: p.points, dabs, box: xs.length ? [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)] : null });
  }
  return out;
}
const byId = (drawn) => new Map(drawn.map((s) => [s.id, s]));
const centreY = (s) => (s.box[1] + s.box[3]) / 2;
/// The frames at which the timeline's instance sits on each extreme (held keys of the example).
const EXTREME_FRAMES = { 'approx-head': [0, 20, 46], 'approx-airplane': [0, 26], 'approx-bird': [0, 26], 'approx-moon': [0, 28] };

for (const name of APPROX_EXAMPLES) {
  test(`${name}: in the File menu, under 1 MB, current format, unchanged by save -> load`, () => checkShippedExample(core, name));

  test(`${name}: its objects, poses, paint and silhouettes are sound`, () => {
    const [model] = file(name).models;
    const { approx } = model;
    assert.ok(approx?.objects.length >= 1, 'has objects');
    const curves = new Set(model.extremes.flatMap((e) => e.curves.map((c) => c.id)));
    const objectIds = new Set(approx.objects.map((o) => o.id));
    assert.equal(objectIds.size, approx.objects.length, 'object ids unique');
    for (const o of approx.objects) {
      assert.ok(o.source.closed && o.source.path.points.length >= 8, `${o.id}: a closed drawn source`);
      assert.equal(o.shape, 'auto', `${o.id} is built by Auto (drawn as an ellipse)`);
    }
    // Every extreme posed, once, with a transform per object.
    assert.deepEqual(approx.poses.map((p) => p.extreme).sort(), model.extremes.map((e) => e.id).sort());
    for (const p of approx.poses) assert.equal(p.objects.length, approx.objects.length, `${p.extreme}: a transform per object`);
    assert.ok(approx.paint.length >= 1, 'painted');
    for (const s of approx.paint) {
      const q = s.particles, n = q.object.length;
      assert.ok(n > 0, `${s.id} has particles`);
      for (const k of ['radius', 'opacity', 'angle']) assert.equal(q[k].length, n, `${s.id}.${k}`);
      for (const k of ['position', 'normal']) assert.equal(q[k].length, 3 * n, `${s.id}.${k}`);
      assert.ok(q.object.every((i) => i < approx.objects.length), `${s.id}: object indices in range`);
      assert.ok(s.primitive === '' || curves.has(s.primitive), `${s.id}: primitive ${s.primitive} is a curve of the model`);
      assert.ok(!curves.has(s.id), `${s.id}: not also a curve id`);
    }
    for (const r of approx.silhouettes) assert.ok(objectIds.has(r.object) && curves.has(r.curve), `silhouette ${r.object} -> ${r.curve}`);
    // The inked outlines are the silhouettes: every curve of every extreme is an object's copy.
    const copies = new Set(approx.silhouettes.map((r) => r.curve));
    for (const e of model.extremes) assert.deepEqual(e.curves.map((c) => c.id).filter((id) => !copies.has(id)), [], `${e.id}: only silhouette copies`);
  });

  test(`${name}: every extreme and the in-betweens draw the paint as dabs, after its primitive`, () => {
    const { approx } = file(name).models[0];
    const paintIds = new Set(approx.paint.map((s) => s.id));
    open(name);
    const frames = core.timelineInfo().frameCount;
    const sample = [...EXTREME_FRAMES[name], Math.floor(frames / 3), Math.floor((2 * frames) / 3)];
    const seen = [];
    for (const f of sample) {
      const drawn = drawnAt(f), order = drawn.map((s) => s.id);
      const painted = drawn.filter((s) => paintIds.has(s.id));
      assert.ok(painted.length >= 1, `frame ${f}: paint drawn`);
      const dabs = painted.reduce((n, s) => n + s.dabs.length, 0);
      assert.ok(dabs >= 50, `frame ${f}: ${dabs} dabs`);
      for (const s of painted) {
        const primitive = approx.paint.find((p) => p.id === s.id).primitive;
        if (primitive) assert.ok(order.indexOf(s.id) > order.indexOf(primitive), `frame ${f}: ${s.id} after ${primitive}`);
        assert.ok(s.dabs.every((d) => Number.isFinite(d.x) && Number.isFinite(d.y) && d.radius > 0 && d.opacity >= 0 && d.opacity <= 1), `${s.id}: dabs sound`);
      }
      seen.push(painted.map((s) => s.dabs));
    }
    assert.notDeepEqual(seen[0], seen[1], 'the paint moves with the model');
  });
}

test('approx-head: the beard is under the nose and the moustache between nose and mouth in all three extremes', () => {
  open('approx-head');
  for (const f of EXTREME_FRAMES['approx-head']) {
    const drawn = byId(drawnAt(f));
    const nose = centreY(drawn.get('nose')), mouth = centreY(drawn.get('mouth'));
    assert.ok(nose < mouth, `frame ${f}: the nose above the mouth`);
    const visible = (id) => drawn.get(id).dabs.filter((d) => d.opacity > 0.3);
    const beard = [...visible('beard-dark'), ...visible('beard-light')];
    assert.ok(beard.length > 300, `frame ${f}: ${beard.length} beard dabs visible`);
    assert.deepEqual(beard.filter((d) => d.y <= nose), [], `frame ${f}: beard dabs below the nose (${nose.toFixed(1)})`);
    const tache = visible('moustache');
    assert.ok(tache.length > 200, `frame ${f}: ${tache.length} moustache dabs visible`);
    assert.deepEqual(tache.filter((d) => d.y <= nose || d.y >= mouth), [], `frame ${f}: moustache between nose ${nose.toFixed(1)} and mouth ${mouth.toFixed(1)}`);
  }
  // Turned, the beard goes with the head: its dabs' middle moves the way the nose does.
  const mid = (ds) => ds.reduce((s, d) => s + d.x, 0) / ds.length;
  const [front, right, left] = EXTREME_FRAMES['approx-head'].map((f) => byId(drawnAt(f)));
  const noseX = (d) => (d.get('nose').box[0] + d.get('nose').box[2]) / 2;
  for (const turned of [right, left]) {
    const beardShift = mid(turned.get('beard-dark').dabs) - mid(front.get('beard-dark').dabs);
    const noseShift = noseX(turned) - noseX(front);
    assert.ok(Math.abs(noseShift) > 20 && Math.sign(beardShift) === Math.sign(noseShift), `beard moves ${beardShift.toFixed(1)}, nose ${noseShift.toFixed(1)}`);
  }
});

test('approx-bird: the wing is paint on the body, no curve of its own, in both extremes', () => {
  const [model] = file('approx-bird').models;
  const wing = model.approx.paint.filter((s) => s.id.startsWith('wing-'));
  assert.ok(wing.length >= 3, 'the wing is painted in several strokes');
  assert.ok(model.extremes.every((e) => e.curves.every((c) => !/wing/.test(c.id))), 'no curve is a wing');
  assert.ok(wing.every((s) => s.primitive === 'body'), 'painted on the body');
  open('approx-bird');
  for (const f of EXTREME_FRAMES['approx-bird']) {
    const drawn = byId(drawnAt(f));
    const [x0, y0, x1, y1] = drawn.get('body').box;
    const dabs = wing.flatMap((s) => drawn.get(s.id).dabs);
    assert.ok(dabs.length > 300, `frame ${f}: ${dabs.length} wing dabs`);
    const inside = dabs.filter((d) => d.x > x0 - 8 && d.x < x1 + 8 && d.y > y0 - 8 && d.y < y1 + 8);
    assert.ok(inside.length > 0.95 * dabs.length, `frame ${f}: the wing lies on the body (${inside.length} of ${dabs.length})`);
  }
});

test('approx-moon: many small dabs of many colours on the sphere, turning with it', () => {
  const [model] = file('approx-moon').models;
  assert.ok(model.approx.paint.length >= 5, `${model.approx.paint.length} colours`);
  const total = model.approx.paint.reduce((n, s) => n + s.particles.radius.length, 0);
  assert.ok(total >= 2000, `${total} particles`);
  open('approx-moon');
  const counts = [];
  for (const f of EXTREME_FRAMES['approx-moon']) {
    const drawn = drawnAt(f), moon = drawn.find((s) => s.id === 'moon');
    const [x0, y0, x1, y1] = moon.box, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, r = (x1 - x0) / 2;
    const dots = drawn.filter((s) => s.id.startsWith('dots-'));
    // A swept Paint stroke keeps a faded-out dab next to each shown one: count the shown.
    const dabs = dots.flatMap((s) => s.dabs).filter((d) => d.opacity > 0.05);
    assert.ok(dabs.length > 1000, `frame ${f}: ${dabs.length} dabs (the far side left out)`);
    assert.ok(dabs.length < 0.7 * total, `frame ${f}: the far side is not drawn (${dabs.length} of ${total})`);
    assert.ok(dabs.every((d) => d.radius < 12), 'small dabs');
    assert.ok(dabs.every((d) => Math.hypot(d.x - cx, d.y - cy) < r + 2), `frame ${f}: every dab on the moon's disc`);
    counts.push(dots.map((s) => s.dabs.length));
  }
  assert.notDeepEqual(counts[0], counts[1], 'turned, other dabs come into view');
});
