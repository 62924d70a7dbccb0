// Level 2 in the browser, with real pen events through the DevTools protocol and the Skeleton,
// Bone pose and timeline controls: a torso and a two-segment arm made into a model, the arm's
// bones dragged out with the Bone tool, its parts bound in the panel; posed out of the drawing
// plane the arm passes behind the torso (its pixels covered by the torso's fill) or in front,
// as the depth order says; the Pose tool drags the arm's end by IK; the pose and the pixels come
// back the same after a save and reload.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, samePixels, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

// Scene px; the canvas of the 1000 x 920 window is 700 x 630 CSS px at zoom 1, so the hand stays
// well inside it (a pen leaving the canvas ends its stroke).
const TORSO = [200, 180, 340, 460];
const SHOULDER = [300, 250], ELBOW = [440, 250], HAND = [560, 250];
// The forearm's stroke starts a little past the elbow: a pen stroke starting within 10 px of
// another's end extends that stroke (oversketch), and the arm would be one curve.
const FOREARM_START = [456, 250];
// Inside the torso's outline. The upper arm hangs from a shoulder in it; with only the front
// drawn, each part keeps its front drawing, placed at its bone's projected head: turned back,
// the forearm is drawn from the elbow's new place, over the torso too.
const IN_TORSO = [TORSO[0] + 6, TORSO[1] + 6, TORSO[2] - 6, TORSO[3] - 6];

function boxLoop(x0, y0, x1, y1) {
  const c = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]];
  return c.slice(1).flatMap((p, i) => line(c[i], p, 16).slice(i === 0 ? 0 : 1));
}

/// Pixels of the arm's red in a rectangle of a screenshot.
function redCount(img, [x0, y0, x1, y1]) {
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const o = (y * img.width + x) * 4;
      if (img.data[o] > 150 && img.data[o + 1] < 90 && img.data[o + 2] < 90) n++;
    }
  }
  return n;
}

const click = async (testId) => { await studio.page.getByTestId(testId).click(); await studio.settle(); };
const byId = (list, id) => list.find((x) => x.id === id || x.boneId === id);

/// Canvas CSS px of a scene point under the current view.
const toCanvas = async ([x, y]) => {
  const v = await studio.call((ib) => ib.getView());
  return [x * v.zoom + v.panX, y * v.zoom + v.panY];
};

async function poseFields(yaw, pitch, roll) {
  await studio.openSection('bone-pose');
  for (const [id, v] of [['bone-pose-yaw', yaw], ['bone-pose-pitch', pitch], ['bone-pose-roll', roll]]) {
    await studio.page.getByTestId(id).fill(String(v));
  }
  await click('bone-pose-key');
}

/// Poses of bones equal within half a step of the file's grid for key values (0.0001 degrees,
/// docs/file-format.md): an IK pose has more digits than a saved key keeps.
function assertSamePoses(now, was, what) {
  assert.equal(now.length, was.length, what);
  now.forEach((p, k) => {
    for (const c of ['yaw', 'pitch', 'roll']) {
      assert.ok(Math.abs(p[c] - was[k][c]) <= 0.00005, `${what}: bone ${k} ${c} ${p[c]}, was ${was[k][c]}`);
    }
  });
}

let ids;  // {model, upper, fore, b1, b2, instance}

test('a model with parts and a two-bone arm dragged out with the Bone tool, bound in the panel', async () => {
  await studio.call((ib) => {
    ib.newProject();
    ib.setView({ panX: 0, panY: 0, zoom: 1 });  // scene px = canvas px while drawing and tapping
    ib.setTool('pen');
    ib.setBrush({ color: '#000000', minWidth: 3, maxWidth: 3, stabiliser: 0, fillClosed: true, fillColor: '#3060ff' });
  });
  await studio.stroke(boxLoop(...TORSO));
  await studio.call((ib) => ib.setBrush({ color: '#d01010', minWidth: 10, maxWidth: 10, fillClosed: false }));
  await studio.stroke(line(SHOULDER, ELBOW, 30));
  await studio.stroke(line(FOREARM_START, HAND, 30));
  await studio.call((ib) => ib.selectAll());
  await studio.openSection('models');
  await click('model-new');
  const model = await studio.call((ib) => ib.selectedModel());
  assert.ok(model, 'the model is made from the selected strokes');
  assert.equal((await studio.call((ib) => ib.modelInfo())).extremes[0].curves, 3, 'torso, upper arm, forearm');

  // Two parts, each one curve, chosen with the Select tool and assigned in the Models section.
  for (const at of [[400, 250], [500, 250]]) {
    await studio.openSection('models');
    await click('part-add');
    await studio.call((ib) => { ib.setTool('select'); ib.clearSelection(); });
    await studio.stroke([{ x: at[0], y: at[1] }, { x: at[0], y: at[1] }]);
    assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
    await studio.openSection('models');
    await click('part-assign');
  }
  const parts = (await studio.call((ib) => ib.modelInfo())).parts;
  assert.deepEqual(parts.map((p) => p.curveIds.length), [1, 1]);
  assert.notEqual(parts[0].curveIds[0], parts[1].curveIds[0], 'the upper arm and the forearm are different curves');

  const shown = (testId) => studio.page.getByTestId(testId).isVisible();
  assert.equal(await shown('skeleton-rig'), false, 'no bindings to make before there is a bone');

  await studio.page.keyboard.press('b');
  assert.equal(await studio.call((ib) => ib.getTool()), 'bone');
  await studio.stroke(line(await toCanvas(SHOULDER), await toCanvas(ELBOW), 24));
  await studio.stroke(line(await toCanvas(ELBOW), await toCanvas(HAND), 24));
  const sk = await studio.call((ib) => ib.skeleton());
  assert.equal(sk.bones.length, 2, 'a root bone and a child dragged out of its tail');
  const [b1, b2] = sk.bones;
  assert.equal(b1.parentId, '');
  assert.equal(b2.parentId, b1.id);
  assert.ok(Math.abs(b1.head[0] - SHOULDER[0]) < 3 && Math.abs(b1.head[1] - SHOULDER[1]) < 3, `root head ${b1.head}`);
  assert.ok(Math.abs(b1.length - 140) < 4 && Math.abs(b2.length - 120) < 4, `lengths ${b1.length}, ${b2.length}`);
  assert.equal(await studio.page.getByTestId('bone-list').locator('li').count(), 2);
  assert.equal(await shown('skeleton-rig'), true);
  assert.equal(await shown('skeleton-overrides'), false, 'overrides reorder bound parts: none yet');

  for (const [bone, part] of [[b1, parts[0]], [b2, parts[1]]]) {
    await studio.openSection('skeleton');  // a bone is chosen in the Skeleton section's list
    await studio.page.getByTestId(`bone-${bone.id}`).locator('.name').click();
    await studio.settle();
    assert.equal(await studio.call((ib) => ib.selectedBone()), bone.id);
    await studio.page.getByTestId('bind-part-select').selectOption(part.id);
    await click('bind-part');
  }
  const bindings = (await studio.call((ib) => ib.skeleton())).bindings;
  assert.deepEqual(bindings.map((b) => [b.partId, b.boneId]), [[parts[0].id, b1.id], [parts[1].id, b2.id]]);
  assert.equal(await studio.page.getByTestId('binding-list').locator('li.binding').count(), 2);
  assert.equal(await shown('skeleton-overrides'), true);
  // A blend zone's fields show once the binding shares its points with a second bone.
  const second = studio.page.getByTestId(`binding-second-${parts[0].id}`);
  assert.equal(await shown(`binding-from-${parts[0].id}`), false, 'rigid: no zone');
  await second.selectOption(b2.id);
  assert.equal(await shown(`binding-from-${parts[0].id}`), true);
  await second.selectOption('');

  // A refusal: the upper arm cannot hang from its own child; the core's reason is shown.
  const before = await studio.call((ib) => ib.skeleton());
  await studio.page.getByTestId(`bone-parent-${b1.id}`).selectOption(b2.id);
  await studio.settle();
  const message = await studio.call((ib) => ib.message());
  assert.equal(message.kind, 'error');
  // The core's reason, as the core words it (core/commands/skeleton_edits.cpp), capitalised.
  assert.match(message.text, /^'.+' cannot hang from itself or from a bone it carries$/);
  assert.deepEqual(await studio.call((ib) => ib.skeleton()), before, 'nothing changed');

  await click('scene-add-instance');
  const instance = await studio.call((ib) => ib.scene().instances[0].id);
  ids = { model, upper: parts[0].id, fore: parts[1].id, b1: b1.id, b2: b2.id, instance };
});

test('posed out of the drawing plane, the arm passes behind the torso or in front, as the depth order says', async () => {
  assert.ok(ids, 'the model of the first test');
  await studio.call((ib) => { ib.setTool('pen'); ib.goToFrame(0); });
  await studio.openSection('skeleton');  // a bone is chosen in the Skeleton section's list
  await studio.page.getByTestId(`bone-${ids.b1}`).locator('.name').click();
  assert.match(await studio.textMatching('bone-pose-bone', /frame 0/), /frame 0/);

  const shots = {};
  for (const yaw of [150, -150]) {
    await poseFields(yaw, 0, 0);
    const pose = await studio.call((ib, b) => ib.bonePose(b), ids.b1);
    assert.ok(Math.abs(pose.yaw - yaw) < 1e-6 && pose.pitch === 0 && pose.roll === 0, `pose ${JSON.stringify(pose)}`);
    const order = await studio.call((ib) => ib.partOrder());
    const bones = await studio.call((ib) => ib.screenBones());
    shots[yaw] = { img: await studio.pixels(), order, depth: byId(bones, ids.b1).depth };
  }
  const behind = shots[150].order.indexOf(ids.upper) < shots[150].order.indexOf('') ? 150 : -150;
  const front = -behind;
  const rank = (s, p) => s.order.indexOf(p);
  assert.ok(rank(shots[behind], ids.upper) < rank(shots[behind], ''), `behind: ${shots[behind].order}`);
  assert.ok(rank(shots[front], ids.upper) > rank(shots[front], ''), `in front: ${shots[front].order}`);
  assert.ok(shots[behind].depth > shots[front].depth, 'the arm behind is the farther one (+z away)');

  const region = await Promise.all([IN_TORSO.slice(0, 2), IN_TORSO.slice(2)].map(toCanvas));
  const box = [...region[0], ...region[1]].map(Math.round);
  const redFront = redCount(shots[front].img, box), redBehind = redCount(shots[behind].img, box);
  assert.ok(redFront > 300, `in front, the arm shows over the torso (${redFront} red px)`);
  assert.ok(redBehind < redFront / 20, `behind, the torso's fill covers it (${redBehind} red px)`);
  await poseFields(behind, 0, 0);
  ids.behind = behind;

  // One timeline row per bone; the three tracks keyed together make one diamond.
  const row = studio.page.locator(`[data-testid="tl-rows"] .tl-row[data-object="${ids.instance}"][data-bone="${ids.b1}"]`);
  assert.equal(await row.count(), 1);
  assert.equal(await row.locator('.key').count(), 1);
  assert.equal(await row.getByTestId(`key-${ids.instance}-bone:${ids.b1}-0`).count(), 1);
});

test('the Pose tool drags the arm\'s end by IK with a chain of two; the pose and pixels survive a reload', async () => {
  assert.ok(ids?.behind, 'the pose of the second test');
  await studio.call((ib) => ib.goToFrame(12));
  await studio.openSection('skeleton');  // a bone is chosen in the Skeleton section's list
  await studio.page.getByTestId(`bone-${ids.b1}`).locator('.name').click();
  await poseFields(0, 0, 0);
  await studio.openSection('skeleton');  // a bone is chosen in the Skeleton section's list
  await studio.page.getByTestId(`bone-${ids.b2}`).locator('.name').click();
  await studio.page.getByTestId('ik-chain').fill('2');
  await studio.page.getByTestId('ik-chain').dispatchEvent('change');
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.ikChainLength()), 2);

  await studio.page.getByTestId('ik-chain').blur();  // a field with focus takes the key as typing
  await studio.call((ib) => ib.setCameraView(false));
  await studio.page.keyboard.press('o');
  assert.equal(await studio.call((ib) => ib.getTool()), 'pose');
  assert.equal(await studio.call((ib) => ib.cameraView()), true, 'the Pose tool poses on the camera\'s picture');
  assert.equal(await studio.call((ib) => ib.frame()), 12);
  const start = byId(await studio.call((ib) => ib.screenBones()), ids.b2).tail;
  const target = [start[0] - 60, start[1] + 70];
  const path = line(await toCanvas(start), await toCanvas(target), 30);
  await studio.stroke(path);
  const reached = byId(await studio.call((ib) => ib.screenBones()), ids.b2).tail;
  const miss = Math.hypot(reached[0] - target[0], reached[1] - target[1]);
  assert.ok(miss < 3, `the arm's end follows the target (${miss.toFixed(2)} px off)`);
  const upper12 = await studio.call((ib, b) => ib.bonePose(b), ids.b1);
  assert.ok(Math.abs(upper12.roll) + Math.abs(upper12.yaw) + Math.abs(upper12.pitch) > 1, 'the upper arm turned too: a chain of two');
  // Flip bend (the forearm selected): the elbow goes round to the other side, the hand stays.
  const elbowSide = (bones) => {
    const u = byId(bones, ids.b1), f = byId(bones, ids.b2);
    return (f.tail[0] - u.head[0]) * (u.tail[1] - u.head[1]) - (f.tail[1] - u.head[1]) * (u.tail[0] - u.head[0]);
  };
  const bent = await studio.call((ib) => ib.screenBones());
  await click('pose-flip-bend');
  assert.match((await studio.call((ib) => ib.message())).text, /bend the other way \(keyed at frame 12\)/);
  const flipped = await studio.call((ib) => ib.screenBones());
  assert.ok(elbowSide(bent) * elbowSide(flipped) < 0, 'the elbow is on the other side of the shoulder-hand line');
  const hand = byId(flipped, ids.b2).tail;
  assert.ok(Math.hypot(hand[0] - reached[0], hand[1] - reached[1]) < 0.5, 'the hand stays where it was');
  await studio.call((ib) => ib.undo());
  assert.ok(Math.abs(elbowSide(await studio.call((ib) => ib.screenBones())) - elbowSide(bent)) < 1e-6, 'one undo');

  await studio.call((ib) => { ib.setTool('pen'); ib.goToFrame(12); });
  const posesAt = (frame) => studio.call((ib, a) => { ib.goToFrame(a.frame); return [ib.bonePose(a.b1), ib.bonePose(a.b2)]; },
    { frame, b1: ids.b1, b2: ids.b2 });
  const saved = { 12: await posesAt(12), img12: await studio.pixels(), 0: await posesAt(0), img0: await studio.pixels() };

  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assertSamePoses(await posesAt(0), saved[0], 'same pose at frame 0');
  assert.ok(samePixels(await studio.pixels(), saved.img0), 'same pixels at frame 0');
  assertSamePoses(await posesAt(12), saved[12], 'same pose at frame 12');
  assert.ok(samePixels(await studio.pixels(), saved.img12), 'same pixels at frame 12');
  assert.deepEqual(studio.errors, []);
});

test('a bone\'s diamond dragged along the timeline moves its three keys; one undo puts all three back', async () => {
  assert.ok(ids?.behind, 'the poses of the earlier tests');
  const boneTracks = async () => (await studio.call((ib) => ib.timeline())).tracks
    .filter((t) => t.object === ids.instance && t.property.startsWith(`bone:${ids.b1}.`));
  const before = await boneTracks();
  assert.equal(before.length, 3);
  assert.ok(before.every((t) => t.keys.some((k) => k.frame === 0)), 'keyed together at frame 0');
  const to = 20;
  const { frameCount } = await studio.call((ib) => ib.timeline());
  assert.ok(frameCount > to, `${frameCount} frames`);
  const diamond = studio.page.getByTestId(`key-${ids.instance}-bone:${ids.b1}-0`);
  await diamond.scrollIntoViewIfNeeded();  // the timeline's rows scroll, as a hand scrolls to the bone's
  const d = await diamond.boundingBox();
  const lane = await diamond.locator('..').boundingBox();
  const x = lane.x + ((to + 0.5) * lane.width) / frameCount, y = d.y + d.height / 2;
  await studio.page.mouse.move(d.x + d.width / 2, y);
  await studio.page.mouse.down();
  for (let i = 1; i <= 8; i++) await studio.page.mouse.move(d.x + d.width / 2 + ((x - d.x - d.width / 2) * i) / 8, y);
  await studio.page.mouse.up();
  await studio.settle();
  const moved = await boneTracks();
  for (const t of moved) {
    assert.deepEqual(t.keys.map((k) => k.frame), [12, to].sort((a, b) => a - b), `${t.property} moved with the others`);
  }
  assert.equal(await studio.page.getByTestId(`key-${ids.instance}-bone:${ids.b1}-${to}`).count(), 1);
  await studio.call((ib) => ib.undo());
  assert.deepEqual(await boneTracks(), before, 'one undo: all three keys back at frame 0');
  // The same edits through window.inkbetween, as scripts reach them: each one undo step.
  const b1 = ids.b1;
  assert.equal(await studio.call((ib, b) => ib.moveBoneKey(b, 0, 12), b1), false, 'onto the key at 12: refused');
  assert.match((await studio.call((ib) => ib.message())).text, /at frame 12$/);
  assert.deepEqual(await boneTracks(), before, 'a refusal changes nothing');
  assert.equal(await studio.call((ib, b) => ib.moveBoneKey(b, 0, 6), b1), true);
  assert.equal(await studio.call((ib, b) => ib.setBoneKeyEasing(b, 6, { interpolation: 'hold' }), b1), true);
  for (const t of await boneTracks()) assert.equal(t.keys.find((k) => k.frame === 6)?.interpolation, 'hold', t.property);
  assert.equal(await studio.call((ib, b) => ib.deleteBoneKey(b, 6), b1), true);
  for (const t of await boneTracks()) assert.deepEqual(t.keys.map((k) => k.frame), [12], t.property);
  await studio.call((ib) => { ib.undo(); ib.undo(); ib.undo(); });
  assert.deepEqual(await boneTracks(), before, 'three undos: moved, eased and deleted back');
});

test('a curve chosen with the Select tool is bound to the selected bone by "Bind selected curves"', async () => {
  assert.ok(ids, 'the model of the first test');
  await studio.call((ib, m) => {
    ib.setCameraView(false);
    ib.selectModel(m);
    ib.editExtreme(ib.modelInfo().extremes[0].id);
    ib.setView({ panX: 0, panY: 0, zoom: 1 });
    ib.setTool('select');
    ib.clearSelection();
  }, ids.model);
  const torsoCurve = (await studio.call((ib) => ib.sortingOrder())).curves.find((c) => !c.partId)?.id;
  assert.ok(torsoCurve, 'the torso is a curve in no part');
  await studio.stroke([{ x: TORSO[0], y: 320 }, { x: TORSO[0], y: 320 }]);
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1, 'the torso\'s outline is selected');
  await studio.openSection('skeleton');  // a bone is chosen in the Skeleton section's list
  await studio.page.getByTestId(`bone-${ids.b1}`).locator('.name').click();
  await studio.settle();
  const bindings = (await studio.call((ib) => ib.skeleton())).bindings.length;
  await click('bind-selected');
  const sk = await studio.call((ib) => ib.skeleton());
  assert.deepEqual(sk.bindings.filter((b) => b.curveId).map((b) => [b.curveId, b.boneId]), [[torsoCurve, ids.b1]]);
  assert.equal(sk.bindings.length, bindings + 1);
  assert.equal(await studio.page.getByTestId('binding-list').locator('li.binding').count(), bindings + 1);
  await studio.call((ib) => ib.undo());
  assert.equal((await studio.call((ib) => ib.skeleton())).bindings.length, bindings, 'one undo step');
  assert.deepEqual(studio.errors, []);
});
