// A reload comes back to where the animator was (web/src/studio_place.js): the model selected,
// its sliders where the pen left them, the frame and the camera view; not to the sketch layer.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const sliders = () => studio.call((ib) => ib.snapshot().selection.sliders);

test('after a reload the model is selected again, its sliders where the pen left them, the same in-between shown', async () => {
  await studio.call((ib) => ib.openExample(2));  // the head: extremes at Y 0, 45 and 90
  await studio.call((ib) => { ib.setCameraView(false); ib.selectModel(ib.models()[0].id); });
  await studio.settle();
  await studio.slideWithPen('channel-slider-yaw', 15);  // about 27 degrees: between the front and 45
  const before = await sliders();
  assert.ok(before.model && before.coords[0] > 10 && before.coords[0] < 40, `an in-between: ${JSON.stringify(before)}`);
  assert.equal(before.editing, '', 'no extreme edited there');
  const shown = await studio.pixels();
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.settle();
  assert.deepEqual(await sliders(), before);
  assert.equal(await studio.page.getByTestId('inbetween-badge').isVisible(), true, 'the paper says it shows an in-between');
  const again = await studio.pixels();
  let differ = 0;
  for (let i = 0; i < shown.data.length; i += 4) if (Math.abs(shown.data[i] - again.data[i]) > 8) differ++;
  assert.ok(differ < 50, `the same picture after the reload (${differ} pixels differ)`);
});

test('the camera view and the frame come back too; New starts from the sketch layer and a reload keeps that', async () => {
  await studio.call((ib) => { ib.setCameraView(true); ib.goToFrame(10); });
  await studio.settle();
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.settle();
  assert.deepEqual(await studio.call((ib) => [ib.cameraView(), ib.frame()]), [true, 10]);

  await studio.call((ib) => ib.newProject());
  await studio.settle();
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.settle();
  const s = await sliders();
  assert.equal(s.model, '', 'no model selected in the new project');
  assert.deepEqual(await studio.call((ib) => [ib.cameraView(), ib.frame()]), [false, 0]);
  assert.deepEqual(studio.errors, []);
});
