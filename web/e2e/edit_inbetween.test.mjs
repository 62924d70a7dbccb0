// Drawing on an in-between makes an extreme there (dissertation 3.4), driven as an animator
// would: the head's Y rotation slider dragged with the pen to between two extremes, a pen
// stroke on the paper; the paper says so, one undo takes both back, and the extreme is saved.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';

import { line, startStudio } from './support/studio_page.mjs';

let shipped;  // the example's own extremes (the head has one at Y 0 and at 45, and more)

const SHOTS = process.env.E2E_SHOTS;  // a folder to keep the screenshots in, if set

let studio, close;
before(async () => {
  ({ studio, close } = await startStudio());
  await studio.call((ib) => ib.openExample(2));  // the head: extremes at Y 0, 45, 90, 270 and 315
  await studio.call((ib) => { ib.setCameraView(false); ib.selectModel(ib.models()[0].id); ib.setTool('pen'); });
  await studio.settle();
});
after(() => close());

const extremes = () => studio.call((ib) => ib.modelInfo(ib.models()[0].id).extremes.map((e) => ({ id: e.id, coords: e.coords })));
const shot = async (name) => {
  if (!SHOTS) return;
  mkdirSync(SHOTS, { recursive: true });
  writeFileSync(`${SHOTS}/${name}.png`, await studio.page.screenshot());
};

/// Drags the pen along the Y rotation slider from its left end to `px`.
const dragYawTo = (px) => studio.slideWithPen('channel-slider-yaw', px);

test('a pen stroke on an in-between makes one extreme there, says so, and draws on it', async () => {
  const box = await studio.page.getByTestId('channel-slider-yaw').boundingBox();
  await dragYawTo(25 / 360 * (box.width - 16));  // about Y 25: between the extremes at 0 and 45
  const yaw = await studio.call((ib) => ib.sliders().coords[0]);
  assert.ok(yaw > 5 && yaw < 40, `yaw ${yaw} between the extremes`);
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), true);
  assert.match(await studio.textMatching('pose-state', /in-between/), /in-between \(an edit makes an extreme\)/);
  await shot('1-inbetween');
  const before = await studio.call((ib) => ib.projectText());
  const was = await extremes();
  shipped = was.length;
  assert.ok(shipped >= 2);
  const curves = (await studio.call((ib) => ib.sortingOrder())).curves.length;

  await studio.stroke(line([40, 60], [220, 90], 40));  // on empty paper: a new curve
  const now = await extremes();
  assert.equal(now.length, shipped + 1, 'one extreme more');
  const made = now[shipped];
  assert.ok(Math.abs(made.coords[0] - yaw) < 1e-3, `at the slider's value (${made.coords[0]} vs ${yaw})`);
  assert.equal(made.coords[1], 0);
  assert.match(await studio.textMatching('paper-note', /New extreme/), new RegExp(`^New extreme ${shipped + 1} at Y [\\d.]+°, X 0°\\.$`));
  assert.equal(await studio.page.getByTestId('paper-note').isVisible(), true);
  assert.match(await studio.textMatching('pose-state', /editing/), new RegExp(`editing extreme ${shipped + 1}`));
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), false, 'the paper shows the extreme');
  assert.equal((await studio.call((ib) => ib.sortingOrder())).curves.length, curves + 1, 'the stroke is in it');
  assert.equal(await studio.call((ib) => ib.snapshot().tools.undoLabel), 'Draw');
  await shot('2-new-extreme');

  // One undo: the stroke and the extreme go, the project is exactly as it was.
  await studio.page.keyboard.press('Control+z');
  await studio.settle();
  assert.equal((await extremes()).length, shipped);
  assert.equal(await studio.call((ib) => ib.projectText()), before);
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), true, 'the in-between again');
  assert.equal(await studio.page.getByTestId('paper-note').isVisible(), false, 'the note is taken back too');
  await shot('3-undone');
  await studio.page.keyboard.press('Control+Shift+z');
  await studio.settle();
  assert.equal((await extremes()).length, shipped + 1);
  assert.deepEqual(studio.errors, []);
});

test('the new extreme is saved and comes back with the page', async () => {
  const text = await studio.call((ib) => ib.projectText());
  assert.equal(JSON.parse(text).models[0].extremes.length, shipped + 1);
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.equal(await studio.call((ib) => ib.projectText()), text);
  assert.equal((await extremes()).length, shipped + 1);
});

test('a select tap on an in-between makes no extreme; the camera view refuses the pen and says it is view only', async () => {
  await studio.call((ib) => { ib.setCameraView(false); ib.selectModel(ib.models()[0].id); ib.setChannel('yaw', 70); });
  await studio.settle();
  const before = await studio.call((ib) => ib.projectText());
  await studio.call((ib) => ib.setTool('select'));
  await studio.stroke([{ x: 300, y: 300 }, { x: 300, y: 300 }]);
  assert.equal(await studio.call((ib) => ib.projectText()), before);
  await studio.call((ib) => { ib.setTool('pen'); ib.addInstance(); ib.setCameraView(true); });
  await studio.settle();
  await studio.stroke(line([120, 380], [320, 420], 20));
  assert.equal((await extremes()).length, shipped + 1);
  assert.match((await studio.call((ib) => ib.message())).text, /view only/);
});
