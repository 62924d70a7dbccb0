// Inverse kinematics of a group hierarchy in the browser, driven by real pen events: in the
// camera view the Pose tool drags the hand end of an arm's forearm group, and the upper arm and
// the forearm turn so the hand follows the pen (keyed at the frame, one undo step); joint limits
// set in the Groups section hold on the next drag; saving and opening again keeps both.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';

import { line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

// An arm drawn along +x (shoulder 0, elbow 150, hand 300 model px), one thick straight curve of
// two segments; the upper arm holds all of it, the forearm its second half, hung at the elbow.
const ARM = {
  format: 'inkbetween', version: 7, name: 'arm', strokes: [],
  models: [{
    id: 'm1', name: 'arm',
    channels: [{ id: 'yaw', name: 'Y rotation', kind: 'yaw', min: 0, max: 360, default: 0 },
      { id: 'pitch', name: 'X rotation', kind: 'pitch', min: -90, max: 90, default: 0 }],
    extremes: [{ id: 'e2', coords: [0, 0], curves: [{ id: 's3', style: { color: [0.1, 0.1, 0.15, 1] },
      path: { points: [0, 0, 50, 0, 100, 0, 150, 0, 200, 0, 250, 0, 300, 0], widths: [14, 14, 14, 14, 14, 14, 14], alphas: [1, 1, 1, 1, 1, 1, 1] } }] }],
    groups: [
      { id: 'g4', name: 'upper arm', spans: [{ curve: 's3', from: 0, to: 1 }], anchor: [0, 0] },
      { id: 'g5', name: 'forearm', spans: [{ curve: 's3', from: 0.5, to: 1 }], parent: 'g4', anchor: [150, 0] },
    ],
  }],
  scene: { instances: [{ id: 'i6', model: 'm1', position: [480, 300, 0], orientation: [0, 0, 0] }],
    camera: { position: [0, 0, -1000], orientation: [0, 0, 0], zoom: 1 } },
  timeline: { fps: 24, frameCount: 48, tracks: [] }, nextId: 7,
};

/// The arm's curve as drawn now, in canvas CSS px: its shoulder, elbow and hand.
async function armOnScreen() {
  return studio.call((ib) => {
    ib.renderNow();
    const v = ib.getView();
    for (let i = 0; ; i++) {
      const p = ib.drawingPath(i);
      if (!p) return null;
      if (!p.id.endsWith('s3')) continue;
      const at = (k) => ({ x: p.points[2 * k] * v.zoom + v.panX, y: p.points[2 * k + 1] * v.zoom + v.panY });
      return { shoulder: at(0), elbow: at(3), hand: at(6), rotation: v.rotation };
    }
  });
}

const keyAt = (tl, group, frame) => tl.tracks.find((t) => t.object === 'i6' && t.property === `group:${group}`)
  ?.keys.find((k) => k.frame === frame)?.value;
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
/// A pen drag from a to b ({x, y} canvas CSS px) in `n` steps.
const penDrag = (a, b, n = 30) => studio.stroke(line([a.x, a.y], [b.x, b.y], n, 0.6));

// Shots to be looked at, in $INK_SHOTS (as brush_banding's): the folder is made, not assumed.
const SHOTS = process.env.INK_SHOTS ?? '/tmp/inkbetween-shots';
async function shot(name) {
  const png = await studio.page.screenshot({ animations: 'disabled' });
  mkdirSync(SHOTS, { recursive: true });
  writeFileSync(path.join(SHOTS, `group-reach-${name}.png`), png);
}

test('dragging the hand with the pen turns upper arm and forearm; limits hold; save and open keep both', async () => {
  const loaded = await studio.call((ib, arm) => ib.loadProject(arm), ARM);
  assert.equal(loaded.ok, true, loaded.error);
  await studio.call((ib) => ib.goToFrame(10));
  await studio.page.keyboard.press('o');
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.getTool()), 'pose');
  const rest = await armOnScreen();
  assert.ok(rest && rest.rotation === 0, 'the arm is in the camera picture');
  const reach = dist(rest.shoulder, rest.hand);
  assert.ok(reach > 150, `the arm is big enough to drag (${reach.toFixed(0)} px)`);
  await shot('1-rest');

  // Drag the hand in, down and towards the body: a bent arm can put it there.
  const target = { x: rest.shoulder.x + 0.45 * reach, y: rest.shoulder.y + 0.55 * reach };
  await penDrag(rest.hand, target);
  await shot('2-reached');
  const bent = await armOnScreen();
  assert.ok(dist(bent.hand, target) < 2, `the hand followed the pen to its last point (${dist(bent.hand, target).toFixed(2)} px off)`);
  assert.ok(dist(bent.shoulder, rest.shoulder) < 0.01, 'the shoulder stays');
  assert.ok(dist(bent.elbow, rest.elbow) > 3, `the upper arm turned (the elbow moved ${dist(bent.elbow, rest.elbow).toFixed(1)} px)`);
  let tl = await studio.call((ib) => ib.timeline());
  const upper = keyAt(tl, 'g4', 10), fore = keyAt(tl, 'g5', 10);
  assert.ok(Number.isFinite(upper) && Number.isFinite(fore), 'both groups are keyed at frame 10');
  assert.ok(Math.abs(fore) > 5 && Math.abs(upper) > 1, `the elbow bent (${fore}) and the shoulder turned (${upper})`);

  // One undo takes back the whole drag: both keys.
  await studio.page.keyboard.press('Control+z');
  await studio.settle();
  tl = await studio.call((ib) => ib.timeline());
  assert.equal(keyAt(tl, 'g4', 10), undefined);
  assert.equal(keyAt(tl, 'g5', 10), undefined);
  assert.ok(dist((await armOnScreen()).hand, rest.hand) < 0.01, 'the arm is straight again');

  // Joint limits from the Groups section, where the model's groups are edited (its extreme):
  // the forearm bends at most 25 degrees either way.
  await studio.openSection('models');  // headings the Pose tool's panel keeps closed
  await studio.page.getByTestId('model-m1').click();
  await studio.openSection('pose');
  await studio.page.getByTestId('extreme-e2').click();
  await studio.settle();
  await studio.openSection('groups');
  await studio.page.getByTestId('group-limits-g5').click();
  await studio.settle();
  assert.equal(await studio.page.getByTestId('group-limits-name').textContent(), 'forearm');
  await studio.page.getByTestId('group-limits-on').check();
  await studio.settle();
  await studio.page.getByTestId('group-limit-min').fill('-25');
  await studio.page.getByTestId('group-limit-max').fill('25');
  await studio.page.getByTestId('group-limits-set').click();
  await studio.settle();
  let limits = (await studio.call((ib) => ib.modelGroups('m1'))).find((g) => g.id === 'g5').limits;
  assert.deepEqual(limits, { on: true, min: -25, max: 25 });
  // A bad range is refused with the reason and changes nothing.
  await studio.page.getByTestId('group-limit-min').fill('40');
  await studio.page.getByTestId('group-limits-set').click();
  await studio.settle();
  assert.match((await studio.call((ib) => ib.message())).text, /least angle 40 is above the greatest 25/);
  limits = (await studio.call((ib) => ib.modelGroups('m1'))).find((g) => g.id === 'g5').limits;
  assert.deepEqual(limits, { on: true, min: -25, max: 25 });
  assert.equal(await studio.page.getByTestId('group-limit-min').inputValue(), '-25', 'the field shows the limit kept');

  // Back to the camera's picture; folding the hand onto the shoulder would need about 150 degrees.
  await studio.page.keyboard.press('o');
  await studio.settle();
  const before = await armOnScreen();
  const fold = { x: before.shoulder.x + 0.25 * reach, y: before.shoulder.y + 0.1 * reach };
  await penDrag(before.hand, fold);
  await shot('3-limited');
  tl = await studio.call((ib) => ib.timeline());
  const limited = keyAt(tl, 'g5', 10);
  assert.ok(Number.isFinite(limited) && Math.abs(limited) <= 25 + 1e-6, `the forearm stays within its limits (${limited})`);
  const after = await armOnScreen();
  assert.ok(dist(after.hand, fold) > 20, 'the limits keep the hand from folding onto the shoulder');
  assert.ok(Math.abs(Math.atan2(after.hand.y - after.elbow.y, after.hand.x - after.elbow.x)
    - Math.atan2(after.elbow.y - after.shoulder.y, after.elbow.x - after.shoulder.x)) * 180 / Math.PI <= 25.5,
  'on screen the elbow bends no more than 25 degrees');

  // Save and open again: the limits and the keys are there.
  const keys = { upper: keyAt(tl, 'g4', 10), fore: limited };
  const text = await studio.call((ib) => ib.projectText());
  assert.match(text, /"limits":\{"on":true,"min":-25,"max":25\}/);
  assert.equal((await studio.call((ib) => ib.loadProject(ib.projectText()))).ok, true);
  await studio.reload();
  await studio.call((ib, t) => ib.loadProject(t), text);
  limits = (await studio.call((ib) => ib.modelGroups('m1'))).find((g) => g.id === 'g5').limits;
  assert.deepEqual(limits, { on: true, min: -25, max: 25 });
  tl = await studio.call((ib) => ib.timeline());
  assert.ok(Math.abs(keyAt(tl, 'g4', 10) - keys.upper) < 1e-3 && Math.abs(keyAt(tl, 'g5', 10) - keys.fore) < 1e-3,
    'the keys came back');
  await studio.call((ib) => ib.goToFrame(10));
  await studio.page.keyboard.press('o');
  await studio.settle();
  assert.ok(dist((await armOnScreen()).hand, after.hand) < 0.05, 'the reopened arm is drawn where it was');
  await shot('4-reopened');
  assert.deepEqual(studio.errors, []);
});
