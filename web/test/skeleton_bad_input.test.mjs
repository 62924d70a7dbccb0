// Bad skeleton input through the App never changes the open project: a project file with a
// bone cycle, a binding to a missing bone, weights not summing to 1 or a non-finite rotation
// is refused with a message saying what is wrong, and the page's own calls with impossible
// values are refused as values (false, "" or null, with lastError), the saved JSON unchanged.
import test from 'node:test';
import assert from 'node:assert/strict';

import { figure } from './support/figure.mjs';

/// The saved figure (weights on the forearm, a posed shoulder) and a way to spoil a copy of it.
async function savedFigure() {
  const f = await figure();
  assert.ok(f.core.setBindingWeights(f.model, f.fore, '', f.shoulder, [0, 0.5, 0.5, 0.3, 1, 0]), f.core.lastError());
  assert.ok(f.core.poseBone(f.inst, f.shoulder, 30, 0, 0), f.core.lastError());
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
    const r = core.loadProject(bad);
    assert.equal(r.ok, false);
    assert.match(r.error, message);
    assert.equal(core.saveProject(), text);
    assert.equal(core.documentRevision(), revision);
    core.dispose();
  });
}

test('the unspoilt file opens (the spoilt copies differ from it only where spoilt)', async () => {
  const { core, text, spoilt } = await savedFigure();
  const same = spoilt(() => {});
  const r = core.loadProject(same);
  assert.ok(r.ok, r.error);
  assert.equal(core.saveProject(), text);
  core.dispose();
});

test('impossible skeleton edits from the page are refused as values with nothing changed', async () => {
  const { core, model, torso, upper, fore, shoulder, elbow, inst } = await figure();
  const refusals = [
    ['addBone NaN', () => core.addBone(model, '', NaN, 0, 10, 0, 'x'), ''],
    ['addBone too short', () => core.addBone(model, '', 10, 10, 10.2, 10, 'x'), ''],
    ['addBone missing parent', () => core.addBone(model, 'b99', 0, 0, 50, 50, 'x'), ''],
    ['addBone missing model', () => core.addBone('m99', '', 0, 0, 50, 50, 'x'), ''],
    ['setBoneParent cycle', () => core.setBoneParent(model, shoulder, elbow), false],
    ['setBoneRest NaN', () => core.setBoneRest(model, shoulder, 100, NaN, 0, 0), false],
    ['setBoneRest length 0', () => core.setBoneRest(model, shoulder, 0, 0, 0, 0), false],
    ['setBoneLimits Infinity', () => core.setBoneLimits(model, elbow, true, -Infinity, 0, 0, 0, 0, 0), false],
    ['bindPart missing bone', () => core.bindPart(model, torso, 'b99'), false],
    ['bindPart missing part', () => core.bindPart(model, 'p99', shoulder), false],
    ['bindPart empty part', () => core.bindPart(model, '', shoulder), false],
    ['weights not in threes', () => core.setBindingWeights(model, fore, '', shoulder, [0, 0.5]), false],
    ['weights not numbers', () => core.setBindingWeights(model, fore, '', shoulder, [0, 'a', 0.5]), false],
    ['weights not an array', () => core.setBindingWeights(model, fore, '', shoulder, 7), false],
    ['weights not summing to 1', () => core.setBindingWeights(model, fore, '', shoulder, [0, 0.7, 0.7]), false],
    ['weights negative', () => core.setBindingWeights(model, fore, '', shoulder, [0, 1.5, -0.5]), false],
    ['override of an unknown kind', () => core.addOrderOverride(model, 'behind', '', fore, upper, '', 0, 1), ''],
    ['override range NaN', () => core.addOrderOverride(model, 'inFront', '', fore, upper, '', NaN, 1), ''],
    ['removeOrderOverride unknown', () => core.removeOrderOverride(model, 'o99'), false],
    ['poseBone NaN', () => core.poseBone(inst, shoulder, NaN, 0, 0), false],
    ['poseBone missing instance', () => core.poseBone('i99', shoulder, 10, 0, 0), false],
    ['poseBone missing bone', () => core.poseBone(inst, 'b99', 10, 0, 0), false],
    ['reachFor fractional chain', () => core.reachFor(inst, elbow, 1.5, 300, 200), false],
    ['reachFor chain 0', () => core.reachFor(inst, elbow, 0, 300, 200), false],
    ['reachFor NaN target', () => core.reachFor(inst, elbow, 2, NaN, 200), false],
    ['pastePose not a list', () => core.pastePose(inst, { boneId: shoulder }), false],
    ['pastePose entry without angles', () => core.pastePose(inst, [{ boneId: shoulder, yaw: 1 }]), false],
    ['pastePose NaN', () => core.pastePose(inst, [{ boneId: shoulder, yaw: NaN, pitch: 0, roll: 0 }]), false],
    ['pastePose null entry', () => core.pastePose(inst, [null]), false],
    ['createPartExtreme unbound part', () => core.createPartExtreme(inst, torso), ''],
    ['deleteBone missing', () => core.deleteBone(model, 'b99'), false],
    ['renameBone missing', () => core.renameBone(model, 'b99', 'x'), false],
    ['unbind a part not bound', () => core.unbind(model, torso, ''), false],
    ['setPoseInstance missing', () => core.setPoseInstance('i99'), false],
    ['setIkChainLength 0', () => core.setIkChainLength(0), false],
    ['setIkChainLength fractional', () => core.setIkChainLength(2.5), false],
    ['setTool unknown', () => core.setTool('bones'), false],
  ];
  for (const [what, call, refused] of refusals) {
    assert.ok(core.poseBone(inst, elbow, 0, 0, 0), core.lastError());  // a success clears lastError: each refusal says its own why
    assert.equal(core.lastError(), '');
    const project = core.saveProject();
    assert.equal(call(), refused, what);
    assert.ok(core.lastError().length > 0, `${what}: says why`);
    assert.equal(core.saveProject(), project, `${what}: nothing changed`);
  }
  assert.equal(core.ikChainLength(), 1, 'the chain length kept');
  assert.equal(core.getTool(), 'pen', 'the tool kept');
  assert.equal(core.partOrder('i99'), null);
  assert.match(core.lastError(), /i99/);
  assert.equal(core.screenBones('i99'), null);
  assert.equal(core.bonePose(inst, 'b99'), null);
  assert.equal(core.bonePose('i99', shoulder), null);
  assert.equal(core.skeleton('m99'), null);
  assert.deepEqual(core.copyPose('i99'), []);
  core.dispose();
});
