// Brushes in the real browser: Paint picked in the panel and painted with pen events covers at
// its opacity even over itself; a PNG loaded through the tip picker paints its shape, is saved
// in the project and comes back with it; a broken PNG is refused with a message and changes
// nothing; the painted example plays without popping.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLES } from '../src/project_files.js';
import { encodePng } from '../test/support/png_encode.mjs';
import { differingPixels, inkCount, inkHeightAt, line, rgbAt, samePixels, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

const slider = (id, value) => studio.page.getByTestId(id).fill(String(value));
const RED = '#c81e1e';

/// A pen stroke right along y0, then back left along y1 (the two passes overlap in a band).
function thereAndBack(y0, y1, x0 = 120, x1 = 520) {
  return [...line([x0, y0], [x1, y0], 60, 0.8), ...line([x1, y1], [x0, y1], 60, 0.8).slice(1)];
}

test('Paint picked in the panel paints with pen events at its opacity, also where the stroke passes over itself', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.page.getByTestId('brush-paint').click();
  await studio.page.getByTestId('brush-color').fill(RED);
  await slider('width-max', 30);
  await slider('width-min', 30);
  await slider('brush-opacity', 0.5);
  await slider('brush-softness', 0);
  assert.equal(await studio.page.getByTestId('brush-paint').getAttribute('aria-checked'), 'true');
  await studio.stroke(thereAndBack(200, 215));
  const img = await studio.pixels();
  const once = rgbAt(img, 320, 192);   // only the first pass
  const twice = rgbAt(img, 320, 208);  // both passes
  assert.ok(once[0] > 200 && once[1] < 215 && once[1] > 60, `half-covered red, not white or full red: ${once}`);
  for (let k = 0; k < 3; k++) {
    assert.ok(Math.abs(once[k] - twice[k]) <= 3, `one pass ${once} and two passes ${twice} look the same`);
  }
  const project = await studio.call((ib) => ib.getProject());
  assert.equal(project.strokes.length, 1);
  assert.equal(project.strokes[0].style.brush.kind, 'paint');
  assert.deepEqual(studio.errors, []);
});

// A 32 px tip whose paint is a small disc (radius 4 px) in its middle: painted at 40 px it lays
// a band about 10 px tall where the round tip lays 40.
const smallDot = encodePng(32, 32, (x, y) => [0, 0, 0, Math.hypot(x + 0.5 - 16, y + 0.5 - 16) <= 4 ? 255 : 0]);

test('a PNG loaded through the file input becomes the chosen tip and paints its shape', async () => {
  await studio.call((ib) => ib.newProject());
  await studio.page.getByTestId('brush-paint').click();
  await slider('width-max', 40);
  await slider('width-min', 40);
  await slider('brush-opacity', 1);
  await studio.stroke(line([120, 120], [520, 120], 60, 0.8));
  await studio.page.getByTestId('tip-file-input').setInputFiles({ name: 'small dot.png', mimeType: 'image/png', buffer: Buffer.from(smallDot) });
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="tip-list"] [data-tip-id][aria-selected="true"]'));
  assert.match(await studio.page.getByTestId('status').textContent(), /small dot/);
  await studio.stroke(line([120, 300], [520, 300], 60, 0.8));
  const img = await studio.pixels();
  const round = inkHeightAt(img, 320, 60, 180);
  const tipped = inkHeightAt(img, 320, 240, 360);
  assert.ok(round >= 36, `the round tip paints the full 40 px (${round})`);
  assert.ok(tipped >= 5 && tipped <= 16, `the small-dot tip paints about 10 px (${tipped})`);
  const project = await studio.call((ib) => ib.getProject());
  assert.equal(project.tips.length, 1);
  assert.equal(project.strokes[1].style.brush.tip, project.tips[0].id);
});

test('saved, reloaded and opened again: the same strokes, the same tip, the same pixels', async () => {
  const project = await studio.call((ib) => ib.getProject());
  const painted = await studio.pixels();
  // The file keeps places to a few decimals: what it shows once opened, to the level.
  await studio.call((ib, p) => ib.loadProject(p), project);
  const pixels = await studio.pixels();
  assert.equal(differingPixels(pixels, painted, 8), 0, 'opening the saved file shows what was painted');
  await studio.reload();
  await studio.call((ib) => ib.newProject());
  await studio.page.getByTestId('file-input').setInputFiles({
    name: 'painted.inkbetween.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(project)),
  });
  await studio.textMatching('status', /Opened painted/);
  const opened = await studio.call((ib) => ib.getProject());
  assert.deepEqual(opened.strokes, project.strokes);
  assert.deepEqual(opened.tips, project.tips);
  assert.equal(await studio.page.locator('[data-testid="tip-list"] [data-tip-id]').count(), 1);
  const again = await studio.pixels();
  assert.ok(samePixels(again, pixels), `${differingPixels(again, pixels)} pixels differ`);
});

test('a broken PNG is refused with the core\'s message in the status line, and nothing changes', async () => {
  const project = await studio.call((ib) => ib.getProject());
  const pixels = await studio.pixels();
  const truncated = Buffer.from(smallDot.slice(0, 50));
  await studio.page.getByTestId('tip-file-input').setInputFiles({ name: 'broken.png', mimeType: 'image/png', buffer: truncated });
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="status"]').dataset.kind === 'error');
  const shown = await studio.page.getByTestId('status').textContent();
  assert.match(shown, /broken\.png/);
  assert.match(shown, /Nothing changed/);
  assert.deepEqual(await studio.call((ib) => ib.getProject()), project);
  assert.equal(await studio.page.locator('[data-testid="tip-list"] [data-tip-id]').count(), 1);
  assert.ok(samePixels(await studio.pixels(), pixels));
});

test('another project with a tip of the same id, name and size shows its own thumbnail, not the last one\'s', async () => {
  const ring = encodePng(32, 32, (x, y) => [0, 0, 0, Math.abs(Math.hypot(x + 0.5 - 16, y + 0.5 - 16) - 10) <= 2 ? 255 : 0]);
  const projectWith = async (png) => {
    await studio.call((ib) => ib.newProject());
    await studio.page.getByTestId('tip-file-input').setInputFiles({ name: 'dot.png', mimeType: 'image/png', buffer: Buffer.from(png) });
    await studio.page.waitForFunction(() => document.querySelector('[data-testid="tip-list"] [data-tip-id]'));
    return studio.call((ib) => ib.getProject());
  };
  const shownThumbnail = () => studio.page.evaluate(async () => {
    const img = document.querySelector('[data-testid="tip-list"] [data-tip-id] img');
    return [...new Uint8Array(await (await fetch(img.src)).arrayBuffer())];
  });
  const a = await projectWith(smallDot);
  const b = await projectWith(ring);
  assert.equal(a.tips[0].id, b.tips[0].id, 'both projects call their tip the same');
  assert.equal(a.tips[0].name, b.tips[0].name);
  await studio.call((ib, p) => ib.loadProject(p), a);
  assert.deepEqual(await shownThumbnail(), [...smallDot]);
  await studio.call((ib, p) => ib.loadProject(p), b);
  assert.deepEqual(await shownThumbnail(), [...ring], 'the thumbnail is the opened project\'s ring');
});

test('a PNG far over the limit is refused with its real size, not the size read so far', async () => {
  const project = await studio.call((ib) => ib.getProject());
  // 4x the limit: far enough over that a size read only so far would show less (a larger file
  // took playwright's transfer past the wait on a loaded machine).
  const huge = Buffer.alloc(8 << 20);
  Buffer.from(smallDot).copy(huge);
  await studio.page.getByTestId('tip-file-input').setInputFiles({ name: 'poster.png', mimeType: 'image/png', buffer: huge });
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="status"]').dataset.kind === 'error');
  const shown = await studio.page.getByTestId('status').textContent();
  assert.match(shown, /poster\.png/);
  assert.match(shown, /at most 2 MiB \(this one is 8 MiB\)/);
  assert.deepEqual(await studio.call((ib) => ib.getProject()), project);
});

test('the render quality chosen in the Brush section reaches the core and is remembered after a reload', async () => {
  const quality = studio.page.getByTestId('render-quality');
  assert.equal(await quality.inputValue(), 'high');
  assert.equal(await studio.call((ib) => ib.renderQuality()), 'high');
  await quality.selectOption('fast');
  assert.equal(await studio.call((ib) => ib.renderQuality()), 'fast');
  await studio.reload();
  assert.equal(await studio.call((ib) => ib.renderQuality()), 'fast', 'remembered by the browser');
  assert.equal(await studio.page.getByTestId('render-quality').inputValue(), 'fast');
  // Automation changes it too: the select shows the core's level.
  assert.equal(await studio.call((ib) => ib.setRenderQuality('balanced')), true);
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="render-quality"]').value === 'balanced');
  await studio.page.getByTestId('render-quality').selectOption('high');
  assert.equal(await studio.call((ib) => ib.renderQuality()), 'high');
  assert.deepEqual(studio.errors, []);
});

test('the painted example plays without popping: successive frames differ by small amounts only', async () => {
  const index = EXAMPLES.findIndex((e) => /butterfly/i.test(e.title));
  assert.ok(index >= 0, 'the butterfly is among the examples');
  const opened = await studio.call((ib, i) => ib.openExample(i), index);
  assert.deepEqual(opened, { ok: true });
  const project = await studio.call((ib) => ib.getProject());
  const kinds = new Set(project.models[0].extremes.flatMap((e) => e.curves.map((c) => c.style.brush?.kind ?? 'solid')));
  assert.ok(kinds.has('paint') && kinds.has('air'), `painted with paint and air brushes (${[...kinds]})`);
  assert.ok(await studio.call((ib) => ib.cameraView()), 'it opens on the camera view');

  const frames = [];
  for (let f = 0; f <= 24; f++) {
    await studio.call((ib, n) => ib.goToFrame(n), f);
    frames.push(await studio.pixels());
  }
  const painted = inkCount(frames[0], 0, 0, frames[0].width, frames[0].height, 235);
  assert.ok(painted > 2000, `the butterfly is on the paper (${painted} px)`);
  const steps = frames.slice(1).map((img, i) => differingPixels(frames[i], img, 24));
  const whole = differingPixels(frames[0], frames[12], 24);
  assert.ok(whole > 500, `the wings move between frames 0 and 12 (${whole} px)`);
  // Every step is about as large as a typical one: no frame where paint jumps or flickers.
  const sorted = [...steps].sort((x, y) => x - y);
  const median = (sorted[(sorted.length - 1) >> 1] + sorted[sorted.length >> 1]) / 2;
  const largest = sorted.at(-1);
  assert.ok(median > 0, `the wings move every frame or so (steps ${steps})`);
  assert.ok(largest <= 2.5 * median, `largest step ${largest} px, median ${median} px (steps ${steps})`);
  // And the steps change gradually: no step several times its neighbours'.
  for (let i = 1; i + 1 < steps.length; i++) {
    const near = Math.max(steps[i - 1], steps[i + 1], 50);
    assert.ok(steps[i] <= 3 * near, `step ${i}: ${steps[i]} px beside ${steps[i - 1]} and ${steps[i + 1]}`);
  }
  // The same frame twice is the same picture (the jitter is stable).
  await studio.call((ib) => ib.goToFrame(7));
  const a = await studio.pixels();
  await studio.call((ib) => ib.goToFrame(8));
  await studio.call((ib) => ib.goToFrame(7));
  assert.ok(samePixels(a, await studio.pixels()), 'frame 7 renders the same each time');
});
