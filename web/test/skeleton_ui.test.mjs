// The Skeleton section's and the timeline's bone helpers as specifications (no browser): the
// bone tree's depths, which bones a binding may share with, the blend zone's knots, overrides
// as readable text, pose keys of a bone as one diamond per frame, and the B / O shortcuts.
import test from 'node:test';
import assert from 'node:assert/strict';

import { commandForKey } from '../src/shortcuts.js';
import { blendKnots, blendZone, boneDepths, overrideText, readNumbers, secondBoneChoices } from '../src/skeleton_text.js';
import { deleteDiamond, easeDiamond, keysOfChoice, moveDiamond, rowKeys, rowProperties } from '../src/timeline_keys.js';

const bones = [
  { id: 'b1', name: 'torso', parentId: '' },
  { id: 'b2', name: 'upper arm', parentId: 'b1' },
  { id: 'b3', name: 'forearm', parentId: 'b2' },
  { id: 'b4', name: 'head', parentId: 'b1' },
];

test('bones are indented by their depth in the hierarchy', () => {
  assert.deepEqual([...boneDepths(bones)], [['b1', 0], ['b2', 1], ['b3', 2], ['b4', 1]]);
});

test('a binding shares its points only with its bone\'s parent or children', () => {
  assert.deepEqual(secondBoneChoices(bones, 'b2').map((b) => b.id), ['b1', 'b3']);
  assert.deepEqual(secondBoneChoices(bones, 'b3').map((b) => b.id), ['b2']);
  assert.deepEqual(secondBoneChoices(bones, 'b9'), []);
});

test('a blend zone from..to along the bone becomes two knots, and back', () => {
  assert.deepEqual(blendKnots(0.6, 0.9), [[0.6, 1, 0], [0.9, 0, 1]]);
  assert.deepEqual(blendKnots('0', '1'), [[0, 1, 0], [1, 0, 1]]);
  for (const [from, to] of [[0.5, 0.5], [0.9, 0.2], [-0.1, 0.5], [0.2, 1.5], [NaN, 1], ['x', 1]]) {
    assert.equal(blendKnots(from, to), null, `${from}..${to}`);
  }
  assert.deepEqual(blendZone(blendKnots(0.3, 0.7)), { from: 0.3, to: 0.7 });
  assert.deepEqual(blendZone([]), { from: 0.8, to: 1 }, 'a rigid binding offers a zone near the tail');
});

test('overrides read as sentences with the parts\' and channels\' names', () => {
  const names = { p1: 'Arm', p2: 'Torso', yaw: 'Y rotation' };
  assert.equal(overrideText({ kind: 'inFront', frontPart: 'p1', backPart: 'p2', rangeChannel: '', from: 10, to: 20 }, names),
    'Arm in front of Torso, frames 10-20');
  assert.equal(overrideText({ kind: 'inFront', frontPart: 'p2', backPart: 'p1', rangeChannel: 'yaw', from: 30, to: 60.25 }, names),
    'Torso in front of Arm while Y rotation 30-60.3');
  assert.equal(overrideText({ kind: 'extremeOrder', extremeId: 'e3' }, names), 'Order of extreme e3 while nearest');
});

test('fields are read as numbers, naming the first that is not one', () => {
  assert.deepEqual(readNumbers({ length: '40', yaw: '-12.5' }), { values: { length: 40, yaw: -12.5 } });
  assert.deepEqual(readNumbers({ length: '40', yaw: '' }), { bad: 'yaw' });
  assert.deepEqual(readNumbers({ length: 'abc' }), { bad: 'length' });
});

const tl = { tracks: [
  { object: 'i1', property: 'bone:b2.yaw', keys: [{ frame: 0, value: 10 }, { frame: 12, value: 40 }] },
  { object: 'i1', property: 'bone:b2.pitch', keys: [{ frame: 0, value: 0 }, { frame: 12, value: 5 }] },
  { object: 'i1', property: 'bone:b2.roll', keys: [{ frame: 6, value: 3 }] },
  { object: 'i1', property: 'bone:b3.yaw', keys: [{ frame: 2, value: 1 }] },
  { object: 'i1', property: 'yaw', keys: [{ frame: 4, value: 90 }] },
] };

test('a bone\'s row has one diamond per frame where any of its three tracks is keyed', () => {
  assert.deepEqual(rowProperties({ property: 'bone:b2', bone: 'b2' }), ['bone:b2.yaw', 'bone:b2.pitch', 'bone:b2.roll']);
  assert.deepEqual(rowProperties({ property: 'yaw' }), ['yaw']);
  const keys = rowKeys(tl, 'i1', rowProperties({ property: 'bone:b2', bone: 'b2' }));
  assert.deepEqual(keys.map((k) => [k.frame, k.keys.map((x) => x.property.split('.')[1])]),
    [[0, ['yaw', 'pitch']], [6, ['roll']], [12, ['yaw', 'pitch']]]);
  assert.deepEqual(keysOfChoice(tl, { object: 'i1', property: 'bone:b2', frame: 12 }).map((x) => x.key.value), [40, 5]);
  assert.deepEqual(keysOfChoice(tl, { object: 'i1', property: 'yaw', frame: 4 }).map((x) => x.key.value), [90]);
  assert.deepEqual(keysOfChoice(tl, { object: 'i1', property: 'bone:b2', frame: 3 }), []);
});

// That the three keys move together or not at all is the core's (moveBoneKey is one edit,
// native_tests/edit/pose_key_edits_test.cpp); the timeline's part is to ask for it in one call.
test('a bone\'s diamond is moved, deleted and re-eased by one pose-key call; another row\'s by its key\'s', () => {
  const calls = [];
  const answer = { ok: false, error: 'the core\'s reason' };
  const core = Object.fromEntries(['moveKey', 'moveBoneKey', 'deleteKey', 'deleteBoneKey', 'setKey', 'setBoneKeyInterpolation']
    .map((name) => [name, (...args) => { calls.push([name, ...args]); return answer; }]));
  const bone = { object: 'i1', property: 'bone:b2', frame: 0 };
  const yaw = { object: 'i1', property: 'yaw', frame: 4 };
  const ease = { value: 90, interpolation: 'tcb', tension: 0.5, continuity: 0, bias: -0.5 };
  assert.equal(moveDiamond(core, bone, 5), answer, 'the core\'s result is handed back');
  assert.equal(moveDiamond(core, yaw, 6), answer);
  assert.equal(deleteDiamond(core, bone), answer);
  assert.equal(deleteDiamond(core, yaw), answer);
  assert.equal(easeDiamond(core, bone, ease), answer);
  assert.equal(easeDiamond(core, yaw, ease), answer);
  assert.deepEqual(calls, [
    ['moveBoneKey', 'i1', 'b2', 0, 5], ['moveKey', 'i1', 'yaw', 4, 6],
    ['deleteBoneKey', 'i1', 'b2', 0], ['deleteKey', 'i1', 'yaw', 4],
    ['setBoneKeyInterpolation', 'i1', 'b2', 0, 'tcb', 0.5, 0, -0.5], ['setKey', 'i1', 'yaw', 4, 90, 'tcb', 0.5, 0, -0.5],
  ]);
});

test('B is the Bone tool, O the Pose tool (P stays the pen)', () => {
  assert.equal(commandForKey({ key: 'b' }), 'tool.bone');
  assert.equal(commandForKey({ key: 'O' }), 'tool.pose');
  assert.equal(commandForKey({ key: 'p' }), 'tool.pen');
  assert.equal(commandForKey({ key: 'o', ctrlKey: true }), 'file.open');
});
