// Bad skeleton input through the Studio never changes the open project: a project file with a
// bone cycle, a binding to a missing bone, weights not summing to 1 or a non-finite rotation
// is refused with a message saying what is wrong, and the page's own calls with impossible
// values are refused as values ({ok: false, error} saying why), the saved JSON unchanged.
import test from 'node:test';
import assert from 'node:assert/strict';

import { figure } from './support/figure.mjs';
import { ok, refused } from './support/results.mjs';

/// The saved figure (weights on the forearm, a posed shoulder) and a way to spoil a copy of it.
async function savedFigure() {
  const f = await figure();
  ok(f.core.setBindingWeights(f.model, f.fore, '', f.shoulder, [0, 0.5, 0.5, 0.3, 1, 0]));
  ok(f.core.poseBone(f.inst, f.shoulder, 30, 0, 0));
  const text = f.core.saveProject();
  /// A copy of the file with `spoil(skeleton, file)` applied; NaN-like numbers are written
  /// as the literal `raw` where the placeholder "@@" stands (JSON has no NaN).
  const spoilt = (spoil, raw = '') => {
    const file = JSON.parse(text);
    spoil(file.models.find((m) => m.id === f.model).skeleton, file);
    return JSON.stringify(file).replace('"@@"', raw);
  };
  return { ...f, text, spoilt };
}

const badFiles = [
  ['a bone cycle', (s) => { s.bones[0].parent = s.bones[1].id; }, '', /cycle|loop|parent/i],
  ['a binding to a missing bone', (s) => { s.bindings[0].bone = 'b99'; }, '', /b99/],
  ['weights not summing to 1', (s) => { s.bindings.find((b) => b.secondBone).weights[0] = [0, 0.7, 0.7]; }, '', /weight|sum/i],
  ['a non-finite rest rotation', (s) => { s.bones[1].rest = '@@'; }, '[1e999,0,0,0]', /rest|rotation|quaternion|finite|number/i],
  ['a non-finite bone head', (s) => { s.bones[0].head = '@@'; }, '[1e999,0,0]', /head|finite|number/i],
  ['a pose of a missing bone', (s, file) => { file.timeline.tracks.find((t) => t.property.startsWith('bone:')).property = 'bone:b77.yaw'; },
    '', /b77/],
];

for (const [what, spoil, raw, message] of badFiles) {
  test(`a project file with ${what} is refused and the open project stays`, async () => {
    const { core, text, spoilt } = await savedFigure();
    const bad = spoilt(spoil, raw);
    assert.notEqual(bad, text);
    const revision = core.documentRevision();
    refused(core.loadProject(bad), message);
    assert.equal(core.saveProject(), text);
    assert.equal(core.documentRevision(), revision);
    core.dispose();
  });
}

test('the unspoilt file opens (the spoilt copies differ from it only where spoilt)', async () => {
  const { core, text, spoilt } = await savedFigure();
  const same = spoilt(() => {});
  ok(core.loadProject(same));
  assert.equal(core.saveProject(), text);
  core.dispose();
});

test('impossible skeleton edits from the page are refused as values with nothing changed', async () => {
  const { core, model, torso, upper, fore, shoulder, elbow, inst } = await figure();
  const limits = { on: true, minYaw: -90, maxYaw: 90, minPitch: -45, maxPitch: 45, minRoll: -150, maxRoll: 10 };
  const refusals = [
    ['addBone NaN', () => core.addBone(model, '', NaN, 0, 10, 0, 'x')],
    ['addBone too short', () => core.addBone(model, '', 10, 10, 10.2, 10, 'x')],
    ['addBone missing parent', () => core.addBone(model, 'b99', 0, 0, 50, 50, 'x')],
    ['addBone missing model', () => core.addBone('m99', '', 0, 0, 50, 50, 'x')],
    ['setBoneParent cycle', () => core.setBoneParent(model, shoulder, elbow)],
    ['setBoneRest NaN', () => core.setBoneRest(model, shoulder, 100, NaN, 0, 0)],
    ['setBoneRest length 0', () => core.setBoneRest(model, shoulder, 0, 0, 0, 0)],
    ['setBoneLimits Infinity', () => core.setBoneLimits(model, elbow, { ...limits, minYaw: -Infinity })],
    ['setBoneLimits without a field', () => core.setBoneLimits(model, elbow, { ...limits, maxRoll: undefined })],
    ['setBoneLimits not an object', () => core.setBoneLimits(model, elbow, true)],
    ['bindPart missing bone', () => core.bindPart(model, torso, 'b99')],
    ['bindPart missing part', () => core.bindPart(model, 'p99', shoulder)],
    ['bindPart empty part', () => core.bindPart(model, '', shoulder)],
    ['weights not in threes', () => core.setBindingWeights(model, fore, '', shoulder, [0, 0.5])],
    ['weights not numbers', () => core.setBindingWeights(model, fore, '', shoulder, [0, 'a', 0.5])],
    ['weights not an array', () => core.setBindingWeights(model, fore, '', shoulder, 7)],
    ['weights not summing to 1', () => core.setBindingWeights(model, fore, '', shoulder, [0, 0.7, 0.7])],
    ['weights negative', () => core.setBindingWeights(model, fore, '', shoulder, [0, 1.5, -0.5])],
    ['override of an unknown kind', () => core.addOrderOverride(model, 'behind', '', fore, upper, '', 0, 1)],
    ['override range NaN', () => core.addOrderOverride(model, 'inFront', '', fore, upper, '', NaN, 1)],
    ['removeOrderOverride unknown', () => core.removeOrderOverride(model, 'o99')],
    ['poseBone NaN', () => core.poseBone(inst, shoulder, NaN, 0, 0)],
    ['poseBone missing instance', () => core.poseBone('i99', shoulder, 10, 0, 0)],
    ['poseBone missing bone', () => core.poseBone(inst, 'b99', 10, 0, 0)],
    ['reachFor fractional chain', () => core.reachFor(inst, elbow, 1.5, 300, 200)],
    ['reachFor chain 0', () => core.reachFor(inst, elbow, 0, 300, 200)],
    ['reachFor NaN target', () => core.reachFor(inst, elbow, 2, NaN, 200)],
    ['pastePose not a list', () => core.pastePose(inst, { boneId: shoulder })],
    ['pastePose entry without angles', () => core.pastePose(inst, [{ boneId: shoulder, yaw: 1 }])],
    ['pastePose NaN', () => core.pastePose(inst, [{ boneId: shoulder, yaw: NaN, pitch: 0, roll: 0 }])],
    ['pastePose null entry', () => core.pastePose(inst, [null])],
    ['createPartExtreme unbound part', () => core.createPartExtreme(inst, torso)],
    ['deleteBone missing', () => core.deleteBone(model, 'b99')],
    ['renameBone missing', () => core.renameBone(model, 'b99', 'x')],
    ['unbind a part not bound', () => core.unbind(model, torso, '')],
    ['setPoseInstance missing', () => core.setPoseInstance('i99')],
    ['setIkChainLength 0', () => core.setIkChainLength(0)],
    ['setIkChainLength fractional', () => core.setIkChainLength(2.5)],
    ['setTool unknown', () => core.setTool('bones')],
  ];
  for (const [what, call] of refusals) {
    const project = core.saveProject();
    refused(call(), undefined, what);  // each refusal carries its own reason
    assert.equal(core.saveProject(), project, `${what}: nothing changed`);
  }
  assert.equal(core.ikChainLength(), 1, 'the chain length kept');
  assert.equal(core.getTool(), 'pen', 'the tool kept');
  refused(core.partOrder('i99'), /i99/);
  refused(core.screenBones('i99'), /i99/);
  refused(core.bonePose(inst, 'b99'), /b99/);
  refused(core.bonePose('i99', shoulder), /i99/);
  refused(core.skeleton('m99'), /m99/);
  assert.deepEqual(core.copyPose('i99'), []);
  core.dispose();
});
