// Emotion groups in the real browser (docs/faces.md "Emotion groups"): a face with three emotion
// channels on three parts; its instance's smile, brows and squint set in the timeline; New from
// current names the expression "cheeky", it is renamed, then applied at half its amount at
// another frame with the Amount slider and Apply (the keys hold half the degrees and the picture
// changes); undone; deleted and brought back; saved and reloaded with the group.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { differingPixels, inkCount, startStudio } from './support/studio_page.mjs';

const FACE = readFileSync(new URL('../../native_tests/data/faces/three-emotions.inkbetween.json', import.meta.url), 'utf8');
const SHOTS = process.env.INKBETWEEN_SHOTS;  // a folder to keep the screenshots in, if set

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const byTestId = (id) => page.locator(`[data-testid="${id}"]`);
const typeValue = async (id, value) => { await byTestId(id).fill(String(value)); await byTestId(id).press('Enter'); };
/// The key of instance i18's channel at `frame`, or undefined.
const keyAt = (channel, frame) => studio.call((ib, a) => ib.timeline().tracks
  .find((t) => t.object === 'i18' && t.property === `channel:${a.channel}`)?.keys.find((k) => k.frame === a.frame)?.value,
{ channel, frame });
const shot = async (name) => {
  await studio.settle();
  if (SHOTS) await page.screenshot({ path: `${SHOTS}/faces_groups_${name}.png` });
  return studio.pixels();
};

test('a face set cheeky, kept as a group, renamed, applied at 50 % at another frame, undone, deleted, reloaded', async () => {
  assert.deepEqual(await studio.call((ib, text) => ib.loadProject(text), FACE), { ok: true });
  await studio.openSection('models');
  await byTestId('model-m7').click();
  assert.equal(await studio.call((ib) => ib.selectedModel()), 'm7');
  assert.match(await byTestId('emotion-group-list').textContent(), /None yet/);

  // A neutral face has no expression to keep: refused, with the reason in the status line.
  await byTestId('emotion-group-name').fill('blank');
  await byTestId('emotion-group-new').click();
  assert.match(await studio.textMatching('status', /above 0 %/), /above 0 %/);
  assert.deepEqual(await studio.call((ib) => ib.emotionGroups()), []);

  // The instance's smile 70 %, brows up 40 %, squint 30 % at frame 0, typed in the timeline.
  await typeValue('tl-frame', 0);
  for (const [channel, value] of [['c11', 70], ['c12', 40], ['c13', 30]]) {
    // Straight after the previous key (which redraws the rows, keeping the fields: no retyping).
    await typeValue(`prop-i18-channel:${channel}`, value);
    await studio.settle();
    assert.equal(await keyAt(channel, 0), value, `${channel} keyed at frame 0`);
  }
  if (!(await studio.call((ib) => ib.cameraView()))) await byTestId('tl-camera-view').click();
  assert.equal(await studio.call((ib) => ib.cameraView()), true);
  const cheekyShot = await shot('1_cheeky_frame0');

  // New from current, by the keyboard: the name, then Enter.
  await byTestId('emotion-group-name').fill('cheeky');
  await byTestId('emotion-group-name').press('Enter');
  let groups = await studio.call((ib) => ib.emotionGroups());
  assert.equal(groups.length, 1);
  assert.equal(groups[0].name, 'cheeky');
  assert.deepEqual(groups[0].members, [{ channelId: 'c11', degree: 70 }, { channelId: 'c12', degree: 40 }, { channelId: 'c13', degree: 30 }]);
  const g = groups[0].id;
  assert.match(await studio.textMatching('emotion-group-members', /smile 70 %/), /cheeky: smile 70 %, brows up 40 %, squint 30 %/);

  // Renamed with ✎: type over the name, Enter.
  await byTestId(`emotion-group-rename-${g}`).click();
  await byTestId('inline-edit').fill('impish');
  await byTestId('inline-edit').press('Enter');
  await studio.settle();
  assert.equal((await studio.call((ib) => ib.emotionGroups()))[0].name, 'impish');
  assert.match(await byTestId(`emotion-group-${g}`).textContent(), /impish/);
  assert.match(await studio.textMatching('status', /renamed/), /“cheeky” renamed “impish”/, 'the status line says so, not the old name');

  // Frame 24 still shows the cheeky face (the keys at 0 hold) ...
  await typeValue('tl-frame', 24);
  assert.equal(await studio.call((ib) => ib.cameraView()), true);
  const before24 = await shot('2_frame24_before');
  assert.ok(differingPixels(before24, cheekyShot) < 30, 'frame 24 holds frame 0\'s expression');
  // ... until the group is applied at 50 %: the slider by the keyboard (End, then 5 x PageDown), then Apply.
  await byTestId('emotion-group-amount').focus();
  await page.keyboard.press('End');
  for (let i = 0; i < 5; i++) await page.keyboard.press('PageDown');
  assert.equal(await byTestId('emotion-group-amount').inputValue(), '50');
  assert.equal(await byTestId('emotion-group-amount-value').textContent(), '50 %');
  await byTestId(`emotion-group-select-${g}`).focus();
  await page.keyboard.press('Enter');
  await byTestId('emotion-group-apply').focus();
  await page.keyboard.press('Enter');
  assert.deepEqual([await keyAt('c11', 24), await keyAt('c12', 24), await keyAt('c13', 24)], [35, 20, 15]);
  assert.deepEqual([await keyAt('c11', 0), await keyAt('c12', 0), await keyAt('c13', 0)], [70, 40, 30], 'frame 0 keeps its keys');
  assert.match(await studio.textMatching('status', /impish/), /“impish” at 50 %: keyed at frame 24/);
  const applied = await shot('3_frame24_half');
  const changed = differingPixels(applied, before24);
  assert.ok(changed > 200, `the half-cheeky face differs from the full one (${changed} pixels)`);
  assert.ok(inkCount(applied) > 1000, 'the face is drawn');

  // Undo takes every key of the apply back in one step.
  await studio.call((ib) => ib.undo());
  assert.deepEqual([await keyAt('c11', 24), await keyAt('c12', 24), await keyAt('c13', 24)], [undefined, undefined, undefined]);
  const undone = await shot('4_frame24_undone');
  assert.ok(differingPixels(undone, before24) < 30, 'the picture is back as it was');

  // Deleted with ×, and back with undo.
  await byTestId(`emotion-group-delete-${g}`).click();
  assert.deepEqual(await studio.call((ib) => ib.emotionGroups()), []);
  await studio.call((ib) => ib.undo());
  assert.equal((await studio.call((ib) => ib.emotionGroups())).length, 1);

  // Saved (the autosave) and reloaded: the group is in the project.
  const text = await studio.call((ib) => ib.projectText());
  assert.equal(JSON.parse(text).models[0].emotionGroups[0].name, 'impish');
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.call((ib) => ib.selectModel('m7'));
  await studio.openSection('models');
  groups = await studio.call((ib) => ib.emotionGroups('m7'));
  assert.deepEqual(groups.map((x) => [x.id, x.name, x.members.map((d) => d.degree)]), [[g, 'impish', [70, 40, 30]]]);
  assert.match(await studio.textMatching(`emotion-group-${g}`, /impish/), /impish/);
  await byTestId('emotion-group-apply').scrollIntoViewIfNeeded();
  await shot('5_reloaded_panel');
  assert.deepEqual(studio.errors, []);
});
