// Facial emotion channels in the browser (docs/faces.md, "Blend and mixing"): a face drawn with
// the pen into two parts, an emotion channel made for the mouth in the Models panel, its 100 %
// version made and re-edited with the Group tool, 50 % keyed on the timeline: the mouth moves
// halfway, the eyes not at all, and save and reload give the same picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';

import { differingPixels, line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const SHOTS = new URL('../../build/e2e-shots/', import.meta.url);
async function shot(name) {
  mkdirSync(SHOTS, { recursive: true });
  writeFileSync(new URL(`faces_blend_${name}.png`, SHOTS), await studio.page.screenshot());
}

function boxLoop(x0, y0, x1, y1) {
  const c = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]];
  return c.slice(1).flatMap((p, i) => line(c[i], p, 16).slice(i === 0 ? 0 : 1));
}

/// The control points of curve `id` in the picture shown (the camera's, here).
const shownPoints = (id) => studio.call((ib, curve) => {
  ib.renderNow();
  for (let i = 0; ; i++) {
    const p = ib.drawingPath(i);
    if (!p) return null;
    if (p.id.endsWith(curve)) return Array.from(p.points);
  }
}, id);

let face = {};

/// Equal to the file's grid (a saved point is on 0.001 px).
function samePoints(a, b, what) {
  assert.ok(a && b && a.length === b.length, what);
  for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) < 1e-3, `${what}: ${a[i]} vs ${b[i]}`);
}

test('a face drawn into two parts gets an emotion channel of the mouth in the Models panel', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setBrush({ minWidth: 3, maxWidth: 6, stabiliser: 0 }); });
  const model = await studio.call((ib) => ib.createModel('face'));
  await studio.call((ib) => ib.setTool('pen'));
  await studio.openSection('models');
  await studio.page.getByTestId('part-add').click();  // "part 1", current: the eyes
  await studio.stroke(line([350, 220], [410, 220], 30, 0.6));
  await studio.stroke(line([490, 220], [550, 220], 30, 0.6));
  await studio.page.getByTestId('part-add').click();  // "part 2", current: the mouth
  await studio.stroke(line([360, 420], [540, 420], 60, 0.6));
  const info = await studio.call((ib, id) => ib.modelInfo(id), model);
  assert.equal(info.parts.length, 2);
  assert.deepEqual(info.parts.map((p) => p.curveIds.length), [2, 1]);
  const [eyes, mouth] = info.parts;

  await studio.page.getByTestId('emotion-name').fill('smile');
  await studio.page.getByTestId(`emotion-part-${mouth.id}`).check();
  await studio.page.getByTestId('emotion-add').click();
  await studio.settle();
  const channel = (await studio.call((ib, id) => ib.modelInfo(id), model)).channels.find((c) => c.name === 'smile');
  assert.ok(channel, 'the channel was made');
  assert.deepEqual(channel.parts, [mouth.id]);
  assert.deepEqual([channel.min, channel.max, channel.defaultValue], [0, 100, 0]);
  assert.match(await studio.textMatching(`channel-range-${channel.id}`, /%/), /0…100 % · part 2/);
  // Refused clearly: no part ticked.
  await studio.page.getByTestId(`emotion-part-${mouth.id}`).uncheck();
  await studio.page.getByTestId('emotion-add').click();
  assert.match(await studio.textMatching('status', /part/), /needs at least one part/);
  face = { model, eyes, mouth, channel: channel.id, mouthCurve: mouth.curveIds[0], eyeCurves: eyes.curveIds };
});

test('its 100 % version is made at the slider and re-edited with the Group tool', async () => {
  assert.ok(await studio.call((ib, c) => ib.setChannel(c, 100), face.channel));
  const smile = await studio.call((ib) => ib.createExtreme());
  assert.ok(smile, 'an extreme at smile 100');
  // Lasso the middle of the mouth and pull it down (y grows downwards): the smile.
  await studio.page.keyboard.press('g');
  await studio.stroke(boxLoop(400, 390, 500, 450));
  assert.ok((await studio.call((ib) => ib.pointPick())).length > 0, 'points of the mouth picked');
  await studio.openSection('groups');
  await studio.page.getByTestId('point-dy').fill('36');
  await studio.page.getByTestId('point-apply').click();
  await studio.settle();
  await shot('smile_extreme');
  const info = await studio.call((ib, id) => ib.modelInfo(id), face.model);
  assert.equal(info.extremes.length, 2);
  const project = await studio.call((ib) => ib.getProject());
  const m = project.models[0];
  const curve = (e, id) => e.curves.find((c) => c.id === id);
  const [neutral, smiling] = [m.extremes[0], m.extremes[1]];
  assert.deepEqual(smiling.coords, [0, 0, 100]);
  assert.notDeepEqual(curve(smiling, face.mouthCurve).path.points, curve(neutral, face.mouthCurve).path.points);
  for (const id of face.eyeCurves) assert.deepEqual(curve(smiling, id).path.points, curve(neutral, id).path.points);
  // Re-edit it later: back to the neutral, then to the smile again, and deepen it a little.
  assert.ok(await studio.call((ib, e) => ib.editExtreme(e), neutral.id));
  assert.ok(await studio.call((ib, e) => ib.editExtreme(e), smiling.id));
  await studio.page.keyboard.press('g');
  await studio.stroke(boxLoop(400, 420, 500, 490));
  await studio.page.getByTestId('point-dy').fill('6');
  await studio.page.getByTestId('point-apply').click();
  const again = (await studio.call((ib) => ib.getProject())).models[0].extremes[1];
  assert.notDeepEqual(curve(again, face.mouthCurve).path.points, curve(smiling, face.mouthCurve).path.points, 're-edited');
});

test('keyed at 50 % the mouth moves halfway and the eyes not at all; save and reload keep the picture', async () => {
  const instance = await studio.call((ib) => ib.addInstance());
  assert.ok(instance);
  const keyAt = (value) => studio.call((ib, a) => {
    ib.setKey({ object: a.instance, property: `channel:${a.channel}`, frame: 0, value: a.value });
    ib.goToFrame(0);
    return true;
  }, { instance, channel: face.channel, value });
  await keyAt(0);
  const mouth0 = await shownPoints(face.mouthCurve), eyes0 = await shownPoints(face.eyeCurves[0]);
  await keyAt(100);
  const mouth100 = await shownPoints(face.mouthCurve), eyes100 = await shownPoints(face.eyeCurves[0]);
  await keyAt(50);
  await shot('camera_50');
  const mouth50 = await shownPoints(face.mouthCurve), eyes50 = await shownPoints(face.eyeCurves[0]);
  assert.ok(mouth0 && mouth100 && mouth50, 'the mouth is in the picture');
  assert.equal(mouth50.length, mouth0.length);
  let moved = 0;
  for (let i = 0; i < mouth50.length; i++) {
    assert.ok(Math.abs(mouth50[i] - (mouth0[i] + mouth100[i]) / 2) < 1e-6, `point ${i} halfway`);
    moved = Math.max(moved, Math.abs(mouth100[i] - mouth0[i]));
  }
  assert.ok(moved > 10, `the smile moves the mouth (${moved} px)`);
  assert.deepEqual(eyes50, eyes0, 'the eyes do not move');
  assert.deepEqual(eyes100, eyes0);

  const picture = await studio.pixels();
  const text = await studio.call((ib) => ib.projectText());
  assert.match(text, /"version":11,/);
  assert.ok(text.includes(`"parts":["${face.mouth.id}"]`), 'the channel is saved with its part');
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.call((ib) => { ib.goToFrame(0); });
  samePoints(await shownPoints(face.mouthCurve), mouth50, 'the autosave gives the same mouth');
  await studio.call((ib) => ib.newProject());
  assert.ok((await studio.call((ib, t) => ib.loadProject(t), text)).ok);
  await studio.call((ib) => { ib.goToFrame(0); });
  samePoints(await shownPoints(face.mouthCurve), mouth50, 'the opened file gives the same mouth');
  samePoints(await shownPoints(face.eyeCurves[0]), eyes0, 'and the same eyes');
  await shot('camera_50_reloaded');
  assert.ok(differingPixels(picture, await studio.pixels()) < 50, 'the same picture');
});
