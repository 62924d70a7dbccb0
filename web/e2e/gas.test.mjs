// Gaseous phenomena in the browser, as an animator makes one (docs/gas.md "In the studio",
// docs/ui.md "Gas"): New phenomenon in the Gas section; Boundary A drawn with the pen at once,
// Boundary B and the acceleration curve after their Draw buttons; a puff drawn as a model of its
// own with the pen and ticked as a component; played, the camera's picture changes from frame to
// frame where the particles rise; saved and reloaded (the autosave), the same picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { differingPixels, inkCount, line, startStudio } from './support/studio_page.mjs';
import { shot } from './support/layout_checks.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const click = async (testId) => { await page.getByTestId(testId).click(); await studio.settle(); };
const gasInfo = () => studio.call((ib) => ib.gasInfo());
const cameraView = async (on) => {
  if ((await page.getByTestId('tl-camera-view').getAttribute('aria-pressed')) !== String(on)) await click('tl-camera-view');
};
const ring = (cx, cy, r, n = 40) => Array.from({ length: n + 1 }, (_, i) => {
  const t = (2 * Math.PI * i) / n;
  return { x: cx + r * Math.cos(t), y: cy + r * Math.sin(t), pressure: 0.5 };
});

let gasId = '', puffId = '', centre = null;

test('New phenomenon: the pen draws Boundary A, Draw makes it draw Boundary B and the acceleration curve', async () => {
  await studio.openSection('gas');
  await click('gas-new');
  gasId = await studio.call((ib) => ib.selectedModel());
  let info = await gasInfo();
  assert.ok(info, 'the Gas section shows the new phenomenon');
  assert.equal(info.id, gasId);
  assert.match(await studio.textMatching('gas-status', /Draws nothing yet/), /draw Boundary A and Boundary B in an extreme/);
  await click('tool-pen');
  await studio.call((ib) => ib.setBrush({ color: '#404040', minWidth: 2, maxWidth: 3, fillClosed: false }));
  const box = await page.evaluate(() => window.inkbetween.canvas.getBoundingClientRect().toJSON());
  centre = { x: box.width / 2, y: box.height / 2 };
  // From the chimney (the paper's centre, the phenomenon's origin) up, widening.
  const side = (dx0, dx1) => line([centre.x + dx0, centre.y + 120], [centre.x + dx1, centre.y - 200], 40)
    .map((p, i) => ({ ...p, x: p.x + 6 * Math.sin(i / 7) }));
  await studio.stroke(side(-15, -70));
  await click('gas-draw-boundaryB');
  await studio.stroke(side(15, 90));
  await click('gas-draw-acceleration');
  // Rising to the right: the smoke speeds up as it goes.
  await studio.stroke(line([centre.x - 200, centre.y + 250], [centre.x + 100, centre.y + 200], 30));
  info = await gasInfo();
  assert.deepEqual(info.parts.map((p) => p.curves), [1, 1, 1], 'one curve in each path part');
  assert.equal(await page.getByTestId('gas-part-count-boundaryB').textContent(), '1');
  assert.match(info.problem, /tick a component/);
  await shot(studio, 'gas-1-path');
});

test('a puff drawn with the pen as a model of its own and ticked as a component', async () => {
  await click('tool-select');
  await studio.openSection('models');
  await click('model-new');
  puffId = await studio.call((ib) => ib.selectedModel());
  assert.notEqual(puffId, gasId);
  await click('tool-pen');
  await studio.call((ib) => ib.setBrush({ color: '#303030', minWidth: 2, maxWidth: 3, fillClosed: true, fillColor: '#e8e8ee' }));
  await studio.stroke(ring(centre.x, centre.y, 18));  // about its origin: placed at each particle
  assert.equal(await studio.call((ib, id) => ib.modelInfo(id).extremes[0].curves, puffId), 1);
  await click('tool-select');
  await studio.openSection('models');
  await click(`model-${gasId}`);
  await studio.openSection('gas');
  await page.getByTestId(`gas-components-${puffId}`).check();
  await studio.settle();
  const settings = await studio.call((ib) => ib.gasSettings());
  assert.deepEqual(settings.components, [puffId]);
  assert.equal((await gasInfo()).problem, '');
  // A number typed into its input: the file's field, checked by the core (out of range: refused, kept).
  await page.getByTestId('gas-rate').fill('5000');
  await page.getByTestId('gas-rate').press('Enter');
  await studio.settle();
  assert.equal((await studio.call((ib) => ib.gasSettings())).rate, 20, 'a rate of 5000 is refused');
  assert.match(await page.getByTestId('status').textContent(), /rate: 5000 is outside 0\.\.1000/);
  await page.getByTestId('gas-rate').fill('30');
  await page.getByTestId('gas-rate').press('Enter');
  await studio.settle();
  assert.equal((await studio.call((ib) => ib.gasSettings())).rate, 30);
});

let frames = [];
test('played: particles rise, so the camera\'s picture changes from frame to frame', async () => {
  await cameraView(true);
  for (const f of [12, 24, 36]) {
    await studio.call((ib, n) => ib.goToFrame(n), f);
    frames.push(await studio.pixels());
  }
  const info = await gasInfo();
  assert.ok(info.particles > 10, `${info.particles} particles at ${info.seconds} s`);
  assert.ok(differingPixels(frames[0], frames[1]) > 200, 'frame 12 to 24: the puffs moved');
  assert.ok(differingPixels(frames[1], frames[2]) > 200, 'frame 24 to 36');
  const ink = inkCount(frames[2], 0, 0, frames[2].width, frames[2].height, 120);
  assert.ok(ink > 300, `the puffs' outlines show: ${ink} dark pixels`);
  await shot(studio, 'gas-2-played');
});

test('reloaded (the autosave): the phenomenon, its component and the picture are kept', async () => {
  await studio.call((ib) => ib.goToFrame(36));
  const before = await studio.pixels();
  const settings = await studio.call((ib) => ib.gasSettings());
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  await studio.openSection('models');
  await page.getByTestId(`model-${gasId}`).click();
  assert.deepEqual(await studio.call((ib) => ib.gasSettings()), settings);
  await studio.call((ib) => ib.goToFrame(36));
  await cameraView(true);
  assert.equal(differingPixels(await studio.pixels(), before), 0, 'the same picture at frame 36');
  assert.deepEqual(studio.errors, []);
});
