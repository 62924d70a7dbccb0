// Level 2 through the wasm module, as the bone and pose panels call it: a two-bone arm is
// built and bound, the instance is posed out of the drawing plane (the arm goes behind or in
// front of the torso), inverse kinematics reaches a point, poses are copied and pasted between
// frames, and a saved project opens with the same skeleton, pose keys and drawing order.
import test from 'node:test';
import assert from 'node:assert/strict';

import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';
import { along, distance, ELBOW, figure, gesture, HAND, SHOULDER, screenBone } from './support/figure.mjs';

const TORSO_DEPTH = 1000;  // the instance origin's distance from the camera: the unbound torso's depth
const near = (a, b, tolerance) => distance(a, b) <= tolerance;
const boneTracks = (core) => core.timelineInfo().tracks.filter((t) => t.property.startsWith('bone:'));
const skeletonOf = (core, model) => ok(core.skeleton(model), `the skeleton of ${model}`);

test('a two-bone arm: the child hangs from the parent tail, both parts bound, the bones where drawn', async () => {
  const { core, model, upper, fore, shoulder, elbow, inst, bound } = await figure();
  bound.forEach((r, i) => ok(r, `binding ${i}`));
  const s = skeletonOf(core, model);
  assert.deepEqual(s.bones.map((b) => [b.id, b.name, b.parentId]), [[shoulder, 'shoulder', ''], [elbow, 'elbow', shoulder]]);
  assert.ok(Math.abs(s.bones[0].length - 100) < 1e-9 && Math.abs(s.bones[1].length - 100) < 1e-9);
  assert.deepEqual(s.bindings.map((b) => [b.partId, b.boneId, b.secondBoneId]), [[upper, shoulder, ''], [fore, elbow, '']]);
  assert.equal(core.selectedBone(), elbow, 'the bone added last is selected');
  for (const [id, head, tail] of [[shoulder, SHOULDER, ELBOW], [elbow, ELBOW, HAND]]) {
    const b = screenBone(core, inst, id);
    assert.ok(near(b.head, head, 1e-6) && near(b.tail, tail, 1e-6), `${id} at rest: ${b.head} -> ${b.tail}`);
    assert.ok(Math.abs(b.depth - TORSO_DEPTH) < 1e-6, 'in the drawing plane');
  }
  assert.deepEqual([...ok(core.partOrder(inst))].sort(), ['', upper, fore].sort(), 'bound parts and the unbound torso');
  core.dispose();
});

test('posing the upper arm out of the plane puts the arm behind, then in front of, the torso', async () => {
  const { core, upper, fore, shoulder, inst } = await figure();
  const rest = screenBone(core, inst, shoulder);
  for (const yaw of [-60, 60]) {
    ok(core.poseBone(inst, shoulder, yaw, 0, 0));
    assert.deepEqual(ok(core.bonePose(inst, shoulder)), { yaw, pitch: 0, roll: 0 });
    core.frame();
    const b = screenBone(core, inst, shoulder);
    const behind = b.depth > TORSO_DEPTH;
    assert.equal(behind, yaw < 0, `yaw ${yaw} turns the tail ${yaw < 0 ? 'away from' : 'towards'} the viewer (depth ${b.depth})`);
    assert.ok(near(b.head, rest.head, 1e-6), 'the shoulder stays');
    assert.ok(Math.abs(b.tail[0] - rest.tail[0]) > 10, `the upper arm is foreshortened: ${b.tail} vs ${rest.tail}`);
    const order = ok(core.partOrder(inst));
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
  ok(core.reachFor(inst, elbow, 2, ...target));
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
  ok(core.reachFor(inst, elbow, 2, 330, 190));  // a bent arm
  core.frame();
  const side = () => {
    const u = screenBone(core, inst, shoulder), f = screenBone(core, inst, elbow);
    const d = [f.tail[0] - u.head[0], f.tail[1] - u.head[1]], e = [u.tail[0] - u.head[0], u.tail[1] - u.head[1]];
    return d[0] * e[1] - d[1] * e[0];
  };
  const before = side(), hand = screenBone(core, inst, elbow).tail;
  assert.ok(Math.abs(before) > 100, `the arm is bent (${before})`);
  ok(core.flipBend(inst, elbow));
  core.frame();
  assert.ok(near(screenBone(core, inst, elbow).tail, hand, 0.05), 'the hand stays');
  assert.ok(side() * before < 0, `the elbow went to the other side (${before} -> ${side()})`);
  refused(core.flipBend(inst, shoulder), /no parent/);
  ok(core.undo());
  core.frame();
  assert.ok(Math.abs(side() - before) < 1e-6, 'one undo step');
  core.dispose();
});

test('the Pose tool on the canvas turns the bone whose tail is dragged (FK, chain length 1)', async () => {
  const { core, elbow, inst } = await figure();
  ok(core.setTool('pose'));
  assert.equal(core.getTool(), 'pose');
  assert.equal(core.poseInstance(), inst, 'the only rigged instance is posed');
  ok(core.setIkChainLength(1));
  ok(gesture(core, along(...HAND, 300, 220, 20)), 'the Pose tool takes the drag');
  const forearm = screenBone(core, inst, elbow);
  assert.ok(near(forearm.head, ELBOW, 1e-6), 'it turns about its head');
  const direction = Math.atan2(forearm.tail[1] - forearm.head[1], forearm.tail[0] - forearm.head[0]);
  assert.ok(Math.abs(direction - Math.PI / 2) < 0.05, `points at the release: ${forearm.tail}`);
  assert.ok(ok(core.bonePose(inst, elbow)).roll > 45, 'clockwise on screen is positive roll');
  core.dispose();
});

test('the Bone tool on an extreme adds a root bone from a drag on empty paper', async () => {
  const { core, model } = await figure();
  core.setCameraView(false);
  ok(core.selectModel(model));
  ok(core.setTool('bone'));
  assert.equal(core.getTool(), 'bone');
  ok(gesture(core, along(100, 400, 100, 460)), 'the Bone tool takes the drag');
  const bones = skeletonOf(core, model).bones;
  assert.equal(bones.length, 3, core.toolMessage());
  assert.equal(bones[2].parentId, '');
  assert.ok(Math.abs(bones[2].length - 60) < 1, `length ${bones[2].length}`);
  assert.equal(core.selectedBone(), bones[2].id);
  core.dispose();
});

test('copyPose at one frame and pastePose at another key the same pose there', async () => {
  const { core, shoulder, elbow, inst } = await figure();
  ok(core.poseBone(inst, shoulder, 20, -10, 30));
  ok(core.poseBone(inst, elbow, 0, 15, -40));
  const pose = core.copyPose(inst);
  assert.deepEqual(pose.map((p) => p.boneId).sort(), [shoulder, elbow].sort());
  const at0 = Object.fromEntries(pose.map((p) => [p.boneId, [p.yaw, p.pitch, p.roll]]));
  assert.deepEqual(at0[shoulder], [20, -10, 30]);
  core.goToFrame(10);
  ok(core.poseBone(inst, elbow, 0, 0, 0));  // frame 10 differs until pasted
  ok(core.pastePose(inst, pose));
  for (const id of [shoulder, elbow]) {
    const p = ok(core.bonePose(inst, id));
    assert.deepEqual([p.yaw, p.pitch, p.roll].map((v) => Math.round(v * 1e9) / 1e9), at0[id], id);
  }
  const roll = boneTracks(core).find((t) => t.property === `bone:${elbow}.roll`);
  assert.deepEqual(roll.keys.map((k) => [k.frame, k.value]), [[0, -40], [10, -40]]);
  ok(core.undo());
  assert.equal(ok(core.bonePose(inst, elbow)).roll, 0, 'the paste is one undo step');
  core.dispose();
});

test('a saved project opens with the same skeleton, pose keys and drawing order', async () => {
  const { core, model, upper, fore, shoulder, elbow, inst } = await figure();
  ok(core.setBindingWeights(model, fore, '', shoulder, [0, 0.5, 0.5, 0.3, 1, 0]));
  assert.ok(ok(core.addOrderOverride(model, 'inFront', '', fore, upper, '', 30, 40)));
  const limits = { on: true, minYaw: -90, maxYaw: 90, minPitch: -45, maxPitch: 45, minRoll: -150, maxRoll: 10 };
  ok(core.setBoneLimits(model, elbow, limits));
  assert.deepEqual(skeletonOf(core, model).bones.find((b) => b.id === elbow).limits, limits);
  ok(core.poseBone(inst, shoulder, -60, 0, 0));
  core.goToFrame(12);
  ok(core.poseBone(inst, shoulder, 60, 0, 15));
  ok(core.poseBone(inst, elbow, 0, 0, -30));
  const text = core.saveProject();

  const again = await loadCore();
  ok(again.loadProject(text));
  assert.deepEqual(skeletonOf(again, model), skeletonOf(core, model));
  assert.deepEqual(boneTracks(again), boneTracks(core));
  for (const frame of [0, 3, 12]) {
    core.goToFrame(frame);
    again.goToFrame(frame);
    assert.deepEqual(ok(again.partOrder(inst)), ok(core.partOrder(inst)), `frame ${frame}`);
    assert.deepEqual(ok(again.screenBones(inst)), ok(core.screenBones(inst)), `frame ${frame}`);
  }
  assert.equal(again.saveProject(), text, 'saved again, byte for byte');
  core.dispose();
  again.dispose();
});

test('a bone\'s pose key moves, re-eases and goes as one undo step of its three tracks', async () => {
  const { core, shoulder, inst } = await figure();
  ok(core.poseBone(inst, shoulder, 10, -20, 30));
  core.goToFrame(10);
  ok(core.poseBone(inst, shoulder, 40, 5, -60));
  const before = boneTracks(core);
  const frames = () => boneTracks(core).map((t) => [t.property, t.keys.map((k) => k.frame)]);
  ok(core.moveBoneKey(inst, shoulder, 10, 24));
  assert.deepEqual(frames().map(([, f]) => f), [[0, 24], [0, 24], [0, 24]]);
  ok(core.undo());
  assert.deepEqual(boneTracks(core), before, 'one undo puts all three keys back');
  ok(core.setKey(inst, `bone:${shoulder}.roll`, 15, 1, 'linear', 0, 0, 0));
  const withRoll = boneTracks(core);
  refused(core.moveBoneKey(inst, shoulder, 10, 15), /already has a pose key/, 'the roll track has a key at 15');
  assert.deepEqual(boneTracks(core), withRoll, 'refused: nothing moved');
  ok(core.setBoneKeyInterpolation(inst, shoulder, 10, 'tcb', 0.5, 0, -0.5));
  for (const t of boneTracks(core)) {
    const k = t.keys.find((x) => x.frame === 10);
    assert.deepEqual([k.interpolation, k.tension, k.bias], ['tcb', 0.5, -0.5], t.property);
  }
  refused(core.setBoneKeyInterpolation(inst, shoulder, 10, 'bouncy', 0, 0, 0), /bouncy/);
  ok(core.deleteBoneKey(inst, shoulder, 10));
  assert.ok(boneTracks(core).every((t) => !t.keys.some((k) => k.frame === 10)), 'gone from all three tracks');
  ok(core.undo());
  assert.equal(boneTracks(core).filter((t) => t.keys.some((k) => k.frame === 10)).length, 3, 'one undo');
  core.dispose();
});

test('selectedIds lists the selected curves; bindCurves binds them all to a bone in one undo step', async () => {
  const { core, model, shoulder } = await figure();
  core.setCameraView(false);
  ok(core.selectModel(model));
  ok(core.setTool('select'));
  ok(core.selectAll());
  const ids = [...core.selectedIds()];
  assert.equal(ids.length, core.selectionCount());
  assert.ok(ids.length >= 2, `the torso and the arm's strokes: ${ids}`);
  const partBindings = skeletonOf(core, model).bindings.length;
  ok(core.bindCurves(model, ids.slice(0, 2), shoulder));
  const curveBindings = skeletonOf(core, model).bindings.filter((b) => b.curveId);
  assert.deepEqual(curveBindings.map((b) => [b.curveId, b.boneId]), ids.slice(0, 2).map((id) => [id, shoulder]));
  ok(core.undo());
  assert.equal(skeletonOf(core, model).bindings.length, partBindings, 'both bindings in one undo step');
  refused(core.bindCurves(model, [ids[0], 'nope'], shoulder), undefined, 'an unknown curve');
  refused(core.bindCurves(model, 'c1', shoulder), undefined, 'not a list');
  assert.equal(skeletonOf(core, model).bindings.length, partBindings, 'refused: nothing bound');
  core.clearSelection();
  assert.deepEqual([...core.selectedIds()], []);
  core.dispose();
});
