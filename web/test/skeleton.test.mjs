// Level 2 through the wasm module, as the bone and pose panels call it: a two-bone arm is
// built and bound, the instance is posed out of the drawing plane (the arm goes behind or in
// front of the torso), inverse kinematics reaches a point, poses are copied and pasted between
// frames, and a saved project opens with the same skeleton, pose keys and drawing order.
import test from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';
import { along, distance, ELBOW, figure, gesture, HAND, SHOULDER, screenBone } from './support/figure.mjs';

const TORSO_DEPTH = 1000;  // the instance origin's distance from the camera: the unbound torso's depth
const near = (a, b, tolerance) => distance(a, b) <= tolerance;
const boneTracks = (core) => core.timelineInfo().tracks.filter((t) => t.property.startsWith('bone:'));

test('a two-bone arm: the child hangs from the parent tail, both parts bound, the bones where drawn', async () => {
  const { core, model, upper, fore, shoulder, elbow, inst, bound } = await figure();
  assert.deepEqual(bound, [true, true], core.lastError());
  const s = core.skeleton(model);
  assert.deepEqual(s.bones.map((b) => [b.id, b.name, b.parentId]), [[shoulder, 'shoulder', ''], [elbow, 'elbow', shoulder]]);
  assert.ok(Math.abs(s.bones[0].length - 100) < 1e-9 && Math.abs(s.bones[1].length - 100) < 1e-9);
  assert.deepEqual(s.bindings.map((b) => [b.partId, b.boneId, b.secondBoneId]), [[upper, shoulder, ''], [fore, elbow, '']]);
  assert.equal(core.selectedBone(), elbow, 'the bone added last is selected');
  for (const [id, head, tail] of [[shoulder, SHOULDER, ELBOW], [elbow, ELBOW, HAND]]) {
    const b = screenBone(core, inst, id);
    assert.ok(near(b.head, head, 1e-6) && near(b.tail, tail, 1e-6), `${id} at rest: ${b.head} -> ${b.tail}`);
    assert.ok(Math.abs(b.depth - TORSO_DEPTH) < 1e-6, 'in the drawing plane');
  }
  assert.deepEqual([...core.partOrder(inst)].sort(), ['', upper, fore].sort(), 'bound parts and the unbound torso');
  core.dispose();
});

test('posing the upper arm out of the plane puts the arm behind, then in front of, the torso', async () => {
  const { core, upper, fore, shoulder, inst } = await figure();
  const rest = screenBone(core, inst, shoulder);
  for (const yaw of [-60, 60]) {
    assert.ok(core.poseBone(inst, shoulder, yaw, 0, 0), core.lastError());
    assert.deepEqual(core.bonePose(inst, shoulder), { yaw, pitch: 0, roll: 0 });
    core.frame();
    const b = screenBone(core, inst, shoulder);
    const behind = b.depth > TORSO_DEPTH;
    assert.equal(behind, yaw < 0, `yaw ${yaw} turns the tail ${yaw < 0 ? 'away from' : 'towards'} the viewer (depth ${b.depth})`);
    assert.ok(near(b.head, rest.head, 1e-6), 'the shoulder stays');
    assert.ok(Math.abs(b.tail[0] - rest.tail[0]) > 10, `the upper arm is foreshortened: ${b.tail} vs ${rest.tail}`);
    const order = core.partOrder(inst);
    for (const part of [upper, fore]) {
      assert.equal(order.indexOf(part) < order.indexOf(''), behind, `yaw ${yaw}: ${order.join(' < ')}`);
    }
  }
  const keys = boneTracks(core).map((t) => [t.property, t.keys.map((k) => [k.frame, k.value])]);
  assert.deepEqual(keys.sort(), [[`bone:${shoulder}.pitch`, [[0, 0]]], [`bone:${shoulder}.roll`, [[0, 0]]],
    [`bone:${shoulder}.yaw`, [[0, 60]]]], 'a pose key is the three tracks keyed together at the current frame');
  core.dispose();
});

test('reachFor brings the end of the arm within half a pixel of the target and keys both bones', async () => {
  const { core, shoulder, elbow, inst } = await figure();
  const target = [330, 190];
  assert.ok(core.reachFor(inst, elbow, 2, ...target), core.lastError());
  core.frame();
  const upperArm = screenBone(core, inst, shoulder);
  const forearm = screenBone(core, inst, elbow);
  assert.ok(near(forearm.tail, target, 0.5), `hand at ${forearm.tail}`);
  assert.ok(near(upperArm.head, SHOULDER, 1e-6), 'the chain root stays');
  assert.ok(near(upperArm.tail, forearm.head, 1e-6), 'the elbow stays joined');
  const keyed = new Set(boneTracks(core).map((t) => t.property.split('.')[0]));
  assert.deepEqual([...keyed].sort(), [`bone:${elbow}`, `bone:${shoulder}`].sort());
  core.dispose();
});

test('flipBend turns the elbow to the other side of the shoulder-hand line, the hand kept; a root bone is refused', async () => {
  const { core, shoulder, elbow, inst } = await figure();
  assert.ok(core.reachFor(inst, elbow, 2, 330, 190), core.lastError());  // a bent arm
  core.frame();
  const side = () => {
    const u = screenBone(core, inst, shoulder), f = screenBone(core, inst, elbow);
    const d = [f.tail[0] - u.head[0], f.tail[1] - u.head[1]], e = [u.tail[0] - u.head[0], u.tail[1] - u.head[1]];
    return d[0] * e[1] - d[1] * e[0];
  };
  const before = side(), hand = screenBone(core, inst, elbow).tail;
  assert.ok(Math.abs(before) > 100, `the arm is bent (${before})`);
  assert.ok(core.flipBend(inst, elbow), core.lastError());
  core.frame();
  assert.ok(near(screenBone(core, inst, elbow).tail, hand, 0.05), 'the hand stays');
  assert.ok(side() * before < 0, `the elbow went to the other side (${before} -> ${side()})`);
  assert.equal(core.flipBend(inst, shoulder), false);
  assert.match(core.lastError(), /no parent/);
  assert.ok(core.undo());
  core.frame();
  assert.ok(Math.abs(side() - before) < 1e-6, 'one undo step');
  core.dispose();
});

test('the Pose tool on the canvas turns the bone whose tail is dragged (FK, chain length 1)', async () => {
  const { core, elbow, inst } = await figure();
  assert.ok(core.setTool('pose'));
  assert.equal(core.getTool(), 'pose');
  assert.equal(core.poseInstance(), inst, 'the only rigged instance is posed');
  assert.ok(core.setIkChainLength(1));
  gesture(core, along(...HAND, 300, 220, 20));
  const forearm = screenBone(core, inst, elbow);
  assert.ok(near(forearm.head, ELBOW, 1e-6), 'it turns about its head');
  const direction = Math.atan2(forearm.tail[1] - forearm.head[1], forearm.tail[0] - forearm.head[0]);
  assert.ok(Math.abs(direction - Math.PI / 2) < 0.05, `points at the release: ${forearm.tail}`);
  assert.ok(core.bonePose(inst, elbow).roll > 45, 'clockwise on screen is positive roll');
  core.dispose();
});

test('the Bone tool on an extreme adds a root bone from a drag on empty paper', async () => {
  const { core, model } = await figure();
  core.setCameraView(false);
  assert.ok(core.selectModel(model));
  assert.ok(core.setTool('bone'));
  assert.equal(core.getTool(), 'bone');
  gesture(core, along(100, 400, 100, 460));
  const bones = core.skeleton(model).bones;
  assert.equal(bones.length, 3, core.toolMessage());
  assert.equal(bones[2].parentId, '');
  assert.ok(Math.abs(bones[2].length - 60) < 1, `length ${bones[2].length}`);
  assert.equal(core.selectedBone(), bones[2].id);
  core.dispose();
});

test('copyPose at one frame and pastePose at another key the same pose there', async () => {
  const { core, shoulder, elbow, inst } = await figure();
  core.poseBone(inst, shoulder, 20, -10, 30);
  core.poseBone(inst, elbow, 0, 15, -40);
  const pose = core.copyPose(inst);
  assert.deepEqual(pose.map((p) => p.boneId).sort(), [shoulder, elbow].sort());
  const at0 = Object.fromEntries(pose.map((p) => [p.boneId, [p.yaw, p.pitch, p.roll]]));
  assert.deepEqual(at0[shoulder], [20, -10, 30]);
  core.goToFrame(10);
  core.poseBone(inst, elbow, 0, 0, 0);  // frame 10 differs until pasted
  assert.ok(core.pastePose(inst, pose), core.lastError());
  for (const id of [shoulder, elbow]) {
    const p = core.bonePose(inst, id);
    assert.deepEqual([p.yaw, p.pitch, p.roll].map((v) => Math.round(v * 1e9) / 1e9), at0[id], id);
  }
  const roll = boneTracks(core).find((t) => t.property === `bone:${elbow}.roll`);
  assert.deepEqual(roll.keys.map((k) => [k.frame, k.value]), [[0, -40], [10, -40]]);
  assert.ok(core.undo());
  assert.equal(core.bonePose(inst, elbow).roll, 0, 'the paste is one undo step');
  core.dispose();
});

test('a saved project opens with the same skeleton, pose keys and drawing order', async () => {
  const { core, model, upper, fore, shoulder, elbow, inst } = await figure();
  assert.ok(core.setBindingWeights(model, fore, '', shoulder, [0, 0.5, 0.5, 0.3, 1, 0]), core.lastError());
  assert.ok(core.addOrderOverride(model, 'inFront', '', fore, upper, '', 30, 40), core.lastError());
  assert.ok(core.setBoneLimits(model, elbow, true, -90, 90, -45, 45, -150, 10), core.lastError());
  core.poseBone(inst, shoulder, -60, 0, 0);
  core.goToFrame(12);
  core.poseBone(inst, shoulder, 60, 0, 15);
  core.poseBone(inst, elbow, 0, 0, -30);
  const text = core.saveProject();

  const again = await loadCore();
  const r = again.loadProject(text);
  assert.ok(r.ok, r.error);
  assert.deepEqual(again.skeleton(model), core.skeleton(model));
  assert.deepEqual(boneTracks(again), boneTracks(core));
  for (const frame of [0, 3, 12]) {
    core.goToFrame(frame);
    again.goToFrame(frame);
    assert.deepEqual(again.partOrder(inst), core.partOrder(inst), `frame ${frame}`);
    assert.deepEqual(again.screenBones(inst), core.screenBones(inst), `frame ${frame}`);
  }
  assert.equal(again.saveProject(), text, 'saved again, byte for byte');
  core.dispose();
  again.dispose();
});

test('a bone\'s pose key moves, re-eases and goes as one undo step of its three tracks', async () => {
  const { core, shoulder, inst } = await figure();
  core.poseBone(inst, shoulder, 10, -20, 30);
  core.goToFrame(10);
  core.poseBone(inst, shoulder, 40, 5, -60);
  const before = boneTracks(core);
  const frames = () => boneTracks(core).map((t) => [t.property, t.keys.map((k) => k.frame)]);
  assert.ok(core.moveBoneKey(inst, shoulder, 10, 24), core.lastError());
  assert.deepEqual(frames().map(([, f]) => f), [[0, 24], [0, 24], [0, 24]]);
  assert.ok(core.undo());
  assert.deepEqual(boneTracks(core), before, 'one undo puts all three keys back');
  core.setKey(inst, `bone:${shoulder}.roll`, 15, 1, 'linear', 0, 0, 0);
  const withRoll = boneTracks(core);
  assert.equal(core.moveBoneKey(inst, shoulder, 10, 15), false, 'the roll track has a key at 15');
  assert.match(core.lastError(), /already has a pose key/);
  assert.deepEqual(boneTracks(core), withRoll, 'refused: nothing moved');
  assert.ok(core.setBoneKeyInterpolation(inst, shoulder, 10, 'tcb', 0.5, 0, -0.5), core.lastError());
  for (const t of boneTracks(core)) {
    const k = t.keys.find((x) => x.frame === 10);
    assert.deepEqual([k.interpolation, k.tension, k.bias], ['tcb', 0.5, -0.5], t.property);
  }
  assert.equal(core.setBoneKeyInterpolation(inst, shoulder, 10, 'bouncy', 0, 0, 0), false);
  assert.ok(core.deleteBoneKey(inst, shoulder, 10), core.lastError());
  assert.ok(boneTracks(core).every((t) => !t.keys.some((k) => k.frame === 10)), 'gone from all three tracks');
  assert.ok(core.undo());
  assert.equal(boneTracks(core).filter((t) => t.keys.some((k) => k.frame === 10)).length, 3, 'one undo');
  core.dispose();
});

test('selectedIds lists the selected curves; bindCurves binds them all to a bone in one undo step', async () => {
  const { core, model, shoulder } = await figure();
  core.setCameraView(false);
  assert.ok(core.selectModel(model));
  assert.ok(core.setTool('select'));
  core.selectAll();
  const ids = [...core.selectedIds()];
  assert.equal(ids.length, core.selectionCount());
  assert.ok(ids.length >= 2, `the torso and the arm's strokes: ${ids}`);
  const partBindings = core.skeleton(model).bindings.length;
  assert.ok(core.bindCurves(model, ids.slice(0, 2), shoulder), core.lastError());
  const curveBindings = core.skeleton(model).bindings.filter((b) => b.curveId);
  assert.deepEqual(curveBindings.map((b) => [b.curveId, b.boneId]), ids.slice(0, 2).map((id) => [id, shoulder]));
  assert.ok(core.undo());
  assert.equal(core.skeleton(model).bindings.length, partBindings, 'both bindings in one undo step');
  assert.equal(core.bindCurves(model, [ids[0], 'nope'], shoulder), false, 'an unknown curve');
  assert.equal(core.bindCurves(model, 'c1', shoulder), false, 'not a list');
  assert.equal(core.skeleton(model).bindings.length, partBindings, 'refused: nothing bound');
  core.clearSelection();
  assert.deepEqual([...core.selectedIds()], []);
  core.dispose();
});
