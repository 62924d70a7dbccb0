// The level 3 tools through the wasm module, as the Groups and Deform sections and the pose
// panel call them: a lasso picks points with the Group tool, the numeric transform moves only
// those, named groups save, restore (also in another extreme) and form a hierarchy, two strokes
// deform the pick, every refusal is a value with nothing changed, and each edit is one undo step.
import test from 'node:test';
import assert from 'node:assert/strict';

import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';

/// A mouse gesture through `points` ([x, y] CSS px = scene px at the default view); the core's
/// result for the records.
function gesture(core, points) {
  const q = new RecordQueue();
  points.forEach(([x, y], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 0, 0, x, y, 0.5, 0, 0, i * 8));
  const [x, y] = points[points.length - 1];
  q.push(Phase.Up, 0, 0, x, y, 0.5, 0, 0, points.length * 8);
  const { data, count } = q.take();
  const r = core.pointer(data, count);
  core.frame();
  return r;
}

const along = (x0, y0, x1, y1, n = 40) =>
  Array.from({ length: n + 1 }, (_, i) => [x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n]);
/// A closed loop through the corners, sampled every few px.
const loop = (corners) => [...corners.flatMap((c, i) => along(...c, ...corners[(i + 1) % corners.length], 20).slice(0, -1)), corners[0]];
const box = (x0, y0, x1, y1) => loop([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);

/// Three wavy horizontal lines at y = 100, 200, 300 from x = 40 to 460 (many control points).
function drawLines(core) {
  ok(core.setTool('pen'));
  for (const y of [100, 200, 300]) {
    ok(gesture(core, Array.from({ length: 85 }, (_, i) => [40 + i * 5, y + 12 * Math.sin(i / 6)])), `the line at y ${y}`);
  }
}

const points = (core, i) => [...core.strokePath(i).points];
const pairs = (flat) => Array.from({ length: flat.length / 2 }, (_, k) => [flat[2 * k], flat[2 * k + 1]]);
const insideBox = ([x, y], [x0, y0, x1, y1]) => x >= x0 && x <= x1 && y >= y0 && y <= y1;
const near = (a, b, tolerance = 1e-6) => Math.abs(a[0] - b[0]) <= tolerance && Math.abs(a[1] - b[1]) <= tolerance;

async function studioWithLines() {
  const core = await loadCore();
  drawLines(core);
  return core;
}

test('a lasso with the Group tool picks exactly the control points inside it, across strokes', async () => {
  const core = await studioWithLines();
  ok(core.setTool('group'));
  assert.equal(core.getTool(), 'group');
  const area = [200, 60, 300, 240];
  gesture(core, box(...area));
  const pick = core.pointPick();
  assert.deepEqual(pick.map((p) => p.curveId), [0, 1].map((i) => core.strokePath(i).id), 'the two upper lines, not the lowest');
  for (let i = 0; i < 2; i++) {
    const picked = new Set(pick[i].indices);
    pairs(points(core, i)).forEach((p, k) => assert.equal(picked.has(k), insideBox(p, area), `curve ${i} point ${k} at ${p}`));
  }
  assert.equal(core.pickedPointCount(), pick[0].indices.length + pick[1].indices.length);
  core.dispose();
});

test('the box pick shape picks between the drag ends; an unknown shape is refused', async () => {
  const core = await studioWithLines();
  ok(core.setTool('group'));
  refused(core.setPickShape('circle'), /lasso.*box/);
  assert.equal(core.pickShape(), 'lasso');
  ok(core.setPickShape('box'));
  gesture(core, along(100, 250, 160, 350, 10));
  assert.deepEqual(core.pointPick().map((p) => p.curveId), [core.strokePath(2).id]);
  const picked = new Set(core.pointPick()[0].indices);
  pairs(points(core, 2)).forEach((p, k) => assert.equal(picked.has(k), insideBox(p, [100, 250, 160, 350])));
  core.dispose();
});

test('the numeric transform moves only the picked points, about the pivot, in one undo step', async () => {
  const core = await studioWithLines();
  core.setTool('group');
  gesture(core, box(200, 60, 300, 240));
  const before = [0, 1, 2].map((i) => pairs(points(core, i)));
  const picked = core.pointPick().map((p) => new Set(p.indices));
  const [px, py] = core.pointPivot();
  ok(core.transformPoints(0, 0, 90, 1, 1));
  for (let i = 0; i < 3; i++) {
    pairs(points(core, i)).forEach(([x, y], k) => {
      const [x0, y0] = before[i][k];
      if (i < 2 && picked[i].has(k)) {  // a quarter turn about the pivot (y down: clockwise on screen)
        assert.ok(Math.abs(x - (px - (y0 - py))) < 1e-6 && Math.abs(y - (py + (x0 - px))) < 1e-6, `curve ${i} point ${k}`);
      } else {
        assert.deepEqual([x, y], [x0, y0], `unpicked curve ${i} point ${k} stays exactly`);
      }
    });
  }
  ok(core.undo());
  assert.deepEqual([0, 1, 2].map((i) => pairs(points(core, i))), before);
  core.dispose();
});

test('a saved group restores the same points with its anchor as the pivot, also after re-editing elsewhere', async () => {
  const core = await studioWithLines();
  core.setTool('group');
  gesture(core, box(200, 60, 300, 240));
  const pick = core.pointPick();
  ok(core.setPointPivot(250, 150));
  const id = ok(core.saveGroup('middle', false));
  assert.match(id, /^g\d+$/);
  assert.deepEqual(core.groups().map((g) => [g.id, g.name, g.parentId, g.anchor]), [[id, 'middle', '', [250, 150]]]);
  assert.equal(core.restoredGroup(), id);
  core.clearPointPick();
  assert.equal(core.pickedPointCount(), 0);
  ok(core.restoreGroup(id));
  assert.deepEqual(core.pointPick(), pick);
  assert.deepEqual(core.pointPivot(), [250, 150]);
  ok(core.renameGroup(id, 'waist'));
  assert.equal(core.groups()[0].name, 'waist');
  ok(core.undo());
  assert.equal(core.groups()[0].name, 'middle');
  ok(core.deleteGroup(id));
  assert.deepEqual(core.groups(), []);
  ok(core.undo());
  assert.equal(core.groups().length, 1);
  // Saved with the project and read back.
  const text = core.saveProject();
  core.newProject();
  assert.deepEqual(core.groups(), []);
  ok(core.loadProject(text));
  assert.deepEqual(core.groups().map((g) => g.name), ['middle']);
  core.dispose();
});

test('a model group restores in another extreme of the model; moving it there leaves the first extreme as it was', async () => {
  const core = await studioWithLines();
  ok(core.setTool('select'));
  ok(core.selectAll());
  const model = ok(core.createModel('lines', true));
  ok(core.setTool('group'));
  ok(gesture(core, box(200, 60, 300, 240)));
  const pick = core.pointPick();
  const id = ok(core.saveGroup('middle', false));
  assert.deepEqual(ok(core.modelGroups(model)).map((g) => g.id), [id]);
  const first = core.sliders().editing;
  ok(core.setChannel('yaw', 90));
  ok(core.createExtreme());
  const second = core.sliders().editing;
  assert.notEqual(second, first);
  assert.equal(core.pickedPointCount(), 0, 'a new target forgets the pick');
  ok(core.restoreGroup(id));
  assert.deepEqual(core.pointPick(), pick, 'the copy has the same curves at the same places');
  ok(core.transformPoints(30, 0, 0, 1, 1));
  core.frame();
  const moved = [0, 1].map((i) => pairs([...core.drawingPath(i).points]));
  ok(core.editExtreme(first));
  core.frame();
  const original = [0, 1].map((i) => pairs([...core.drawingPath(i).points]));
  for (let i = 0; i < 2; i++) {
    const picked = new Set(pick[i].indices);
    original[i].forEach(([x, y], k) => {
      if (picked.has(k)) assert.ok(near(moved[i][k], [x + 30, y]), `picked curve ${i} point ${k}`);
      else assert.deepEqual(moved[i][k], [x, y], `unpicked curve ${i} point ${k} stays exactly`);
    });
  }
  core.dispose();
});

test('a parent group carries its child; a link that would loop is refused with nothing changed', async () => {
  const core = await studioWithLines();
  ok(core.setTool('group'));
  gesture(core, box(300, 60, 470, 240));
  const upper = ok(core.saveGroup('upper arm', true));
  gesture(core, box(400, 60, 470, 240));
  const fore = ok(core.saveGroup('forearm', true));
  ok(core.setGroupParent(fore, upper));
  assert.equal(core.groups().find((g) => g.id === fore).parentId, upper);
  const before = core.saveProject();
  refused(core.setGroupParent(upper, fore), /loop|cycle/i);
  assert.equal(core.saveProject(), before);
  const tips = [0, 1].map((i) => pairs(points(core, i)).at(-1));  // the line ends sit in the forearm
  const starts = [0, 1].map((i) => pairs(points(core, i))[0]);
  ok(core.restoreGroup(upper));
  ok(core.transformPoints(0, 0, -30, 1, 1));
  [0, 1].forEach((i) => assert.notDeepEqual(pairs(points(core, i)).at(-1), tips[i], `curve ${i}'s end turned with its parent`));
  [0, 1].forEach((i) => assert.deepEqual(pairs(points(core, i))[0], starts[i], 'the line starts are in no group and stay'));
  core.dispose();
});

test('two strokes with the Deform tool bend only the picked part, one undo step; settings are the core\'s', async () => {
  const core = await studioWithLines();
  assert.deepEqual(core.deformSettings(), { cellsX: 8, cellsY: 8, segments: 8, local: true, reach: 80 });
  ok(core.setDeformSettings(6, 4, 10, false, 80));
  assert.deepEqual(core.deformSettings(), { cellsX: 6, cellsY: 4, segments: 10, local: false, reach: 80 });
  ok(core.setTool('group'));
  ok(gesture(core, box(200, 60, 300, 240)));
  const picked = core.pointPick().map((p) => new Set(p.indices));
  const before = [0, 1, 2].map((i) => pairs(points(core, i)));
  ok(core.setTool('deform'));
  ok(gesture(core, along(200, 150, 300, 150)));
  assert.ok(core.deformSourceReady());
  ok(gesture(core, along(200, 150, 300, 150).map(([x, y]) => [x, y - 40 * Math.sin(((x - 200) / 100) * Math.PI)])));
  assert.equal(core.toolMessage(), '');
  assert.equal(core.deformSourceReady(), false, 'the next stroke is a new source');
  let changed = 0;
  for (let i = 0; i < 3; i++) {
    pairs(points(core, i)).forEach((p, k) => {
      if (i < 2 && picked[i].has(k)) changed += p[0] !== before[i][k][0] || p[1] !== before[i][k][1];
      else assert.deepEqual(p, before[i][k], `unpicked curve ${i} point ${k}`);
    });
  }
  const total = picked.reduce((n, set) => n + set.size, 0);
  assert.ok(total > 0 && changed >= total / 2, `the picked points moved (${changed} of ${total})`);
  ok(core.undo());
  assert.deepEqual([0, 1, 2].map((i) => pairs(points(core, i))), before);
  ok(core.undo(), 'the settings change is its own step');
  assert.equal(core.deformSettings().cellsX, 8);
  core.dispose();
});

test('refusals are values with a message, and the drawing, groups and history stay as they were', async () => {
  const core = await studioWithLines();
  const unchanged = (what, call) => {
    const text = core.saveProject(), revision = core.documentRevision(), undo = core.canUndo();
    const error = refused(call(), undefined, what);
    assert.ok(error.length > 5, `${what}: a reason: "${error}"`);
    assert.equal(core.saveProject(), text);
    assert.equal(core.documentRevision(), revision);
    assert.equal(core.canUndo(), undo);
    return error;
  };
  unchanged('tool', () => core.setTool('lasso'));
  assert.match(unchanged('transform with nothing picked', () => core.transformPoints(10, 0, 0, 1, 1)), /nothing is picked/);
  unchanged('save a group with nothing picked', () => core.saveGroup('nothing', false));
  unchanged('pivot with nothing picked', () => core.setPointPivot(1, 2));
  unchanged('restore an unknown group', () => core.restoreGroup('g999'));
  ok(core.setTool('group'));
  ok(gesture(core, box(200, 60, 300, 240)));
  assert.ok(core.pickedPointCount() > 0, 'points are picked for the refusals below');
  unchanged('scale 0', () => core.transformPoints(0, 0, 0, 0, 1));
  unchanged('not a number', () => core.transformPoints(NaN, 0, 0, 1, 1));
  unchanged('save a group without a name', () => core.saveGroup('', false));
  unchanged('pivot not a number', () => core.setPointPivot(Infinity, 0));
  unchanged('cells 0', () => core.setDeformSettings(0, 8, 8, true, 80));
  unchanged('cells 2.5', () => core.setDeformSettings(2.5, 8, 8, true, 80));
  unchanged('segments 65', () => core.setDeformSettings(8, 8, 65, true, 80));
  unchanged('reach negative', () => core.setDeformSettings(8, 8, 8, true, -1));
  unchanged('anchor of an unknown group', () => core.setGroupAnchor('g999', 0, 0));
  core.dispose();
});

test('a lasso with no area picks nothing and says why; a source drawn over nothing is refused by the Deform tool', async () => {
  const core = await loadCore();
  ok(core.setTool('group'));
  gesture(core, along(10, 10, 200, 10));
  assert.equal(core.pickedPointCount(), 0);
  assert.ok(core.toolMessage().length > 5, `a message: "${core.toolMessage()}"`);
  ok(core.setTool('deform'));
  const text = core.saveProject();
  gesture(core, along(10, 50, 200, 50));
  gesture(core, along(10, 50, 200, 80));
  assert.ok(core.toolMessage().length > 5, `a message: "${core.toolMessage()}"`);
  assert.equal(core.saveProject(), text);
  core.dispose();
});

test('on an in-between a group is picked as shown, and moving its points makes the extreme there', async () => {
  const core = await studioWithLines();
  ok(core.setTool('select'));
  ok(core.selectAll());
  const model = ok(core.createModel('lines', true));
  ok(core.setTool('group'));
  ok(gesture(core, box(200, 60, 300, 240)));
  const id = ok(core.saveGroup('middle', false));
  ok(core.setChannel('yaw', 45));
  assert.equal(core.canDraw(), true);
  const text = core.saveProject();
  ok(core.restoreGroup(id));
  assert.equal(core.saveProject(), text, 'picking is no edit');
  ok(core.transformPoints(5, 0, 0, 1, 1));
  assert.deepEqual(core.modelInfo(model).extremes.map((e) => e.coords), [[0, 0], [45, 0]]);
  ok(core.undo());
  assert.equal(core.saveProject(), text, 'one undo takes the move and the extreme back');
  core.dispose();
});

test('a group of a model is turned per instance by a key on group:<id>, and the pose carries its child', async () => {
  const core = await studioWithLines();
  ok(core.setTool('select'));
  ok(core.selectAll());
  const model = ok(core.createModel('arm', true));
  ok(core.setTool('group'));
  ok(gesture(core, box(300, 60, 470, 240)));
  const upper = ok(core.saveGroup('upper arm', true));
  ok(gesture(core, box(400, 60, 470, 240)));
  const fore = ok(core.saveGroup('forearm', true));
  ok(core.setGroupParent(fore, upper));
  const inst = ok(core.addInstance(model));
  core.setCameraView(true);
  core.goToFrame(0);
  core.frame();
  const still = [0, 1].map((i) => pairs([...core.drawingPath(i).points]));
  // The pose panel's slider: a value set on a group angle becomes a key at this frame.
  ok(core.setProperty(inst, `group:${upper}`, 40));
  const track = core.timelineInfo().tracks.find((t) => t.property === `group:${upper}`);
  assert.deepEqual(track.keys.map((k) => [k.frame, k.value]), [[0, 40]]);
  assert.equal(ok(core.propertyValue(inst, `group:${upper}`)), 40);
  core.frame();
  const posed = [0, 1].map((i) => pairs([...core.drawingPath(i).points]));
  for (let i = 0; i < 2; i++) {
    assert.ok(near(posed[i][0], still[i][0]), 'points outside the hierarchy stay');
    assert.notDeepEqual(posed[i].at(-1), still[i].at(-1), 'the forearm (child) end moved with the upper arm');
  }
  refused(core.setKey(inst, 'group:g999', 0, 10, 'linear', 0, 0, 0), undefined, 'a group the model lacks is refused');
  core.dispose();
});
