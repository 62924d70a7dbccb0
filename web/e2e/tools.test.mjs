// The eraser and the select tool driven by pen events, and the HiDPI canvas.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { inkCount, line, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio({ deviceScaleFactor: 2 }); studio = run.studio; });
after(async () => { await run?.close(); });

test('the canvas backing store is its CSS size times devicePixelRatio', async () => {
  const s = await studio.page.evaluate(() => {
    const c = window.inkbetween.canvas;
    return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight, dpr: devicePixelRatio };
  });
  assert.equal(s.dpr, 2);
  assert.equal(s.w, s.cw * 2);
  assert.equal(s.h, s.ch * 2);
});

test('the whole-stroke eraser removes the strokes the pen rubs over', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ minWidth: 3, maxWidth: 6 }); });
  await studio.stroke(line([100, 100], [400, 100], 40, 0.6));
  await studio.stroke(line([100, 300], [400, 300], 40, 0.6));
  await studio.page.keyboard.press('e');
  assert.equal(await studio.call((ib) => ib.getTool()), 'eraser');
  await studio.call((ib) => ib.setBrush({ eraserMode: 'whole' }));
  await studio.stroke(line([250, 60], [250, 140], 20, 0.5));
  await studio.call((ib) => ib.setTool('pen'));  // hides the eraser's cursor ring
  const img = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 1);
  assert.equal(inkCount(img, 0, 0, img.width, 400), 0, 'the upper stroke is gone');
  assert.ok(inkCount(img, 200, 580, 800, 620) > 200, 'the lower one stays');
});

test('the partial eraser splits a stroke where the pen rubs', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([100, 200], [500, 200], 60, 0.6));
  await studio.call((ib) => { ib.setTool('eraser'); ib.setBrush({ eraserMode: 'partial', eraserSize: 15 }); });
  await studio.stroke(line([300, 150], [300, 250], 20, 0.5));
  await studio.call((ib) => ib.setTool('pen'));
  const img = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 2, 'one stroke became two');
  assert.equal(inkCount(img, 2 * 295, 2 * 180, 2 * 305, 2 * 220), 0, 'a gap where the eraser went');
  assert.ok(inkCount(img, 2 * 120, 2 * 190, 2 * 260, 2 * 210) > 100);
  assert.ok(inkCount(img, 2 * 340, 2 * 190, 2 * 480, 2 * 210) > 100);
});

test('a lasso with the select tool selects the stroke inside it; Delete removes it', async () => {
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); ib.setBrush({ eraserMode: 'whole' }); });
  await studio.stroke(line([150, 150], [250, 160], 20, 0.6));
  await studio.stroke(line([450, 400], [550, 420], 20, 0.6));
  await studio.page.keyboard.press('v');
  const loop = [];
  for (let i = 0; i <= 48; i++) {
    const a = (i / 48) * 2 * Math.PI;
    loop.push({ x: 200 + 90 * Math.cos(a), y: 155 + 60 * Math.sin(a), pressure: 0.5 });
  }
  await studio.stroke(loop);
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
  await studio.page.keyboard.press('Delete');
  await studio.settle();
  const img = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 1);
  assert.equal(inkCount(img, 2 * 100, 2 * 100, 2 * 300, 2 * 220), 0, 'the lassoed stroke is gone');
  assert.ok(inkCount(img, 2 * 440, 2 * 380, 2 * 560, 2 * 440) > 100, 'the other stays');
});

test('Ctrl+A selects everything and Ctrl+D duplicates it', async () => {
  await studio.page.keyboard.press('Control+a');
  assert.equal(await studio.call((ib) => ib.selectionCount()), 1);
  await studio.page.keyboard.press('Control+d');
  await studio.settle();
  assert.equal((await studio.stats()).strokes, 2);
});
