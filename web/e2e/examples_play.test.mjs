// The redrawn examples in the real page, as a new user meets them: chosen from File → Examples,
// then Play. The paper shows the animation in the camera's frame (never blank) and moves: shots
// a moment apart differ. The shots are kept in $INK_SHOTS (if set) to look at.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLES } from '../src/project_files.js';
import { inkCount, samePixels, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio({ width: 1280, height: 900 }); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

for (const name of ['bouncing-ball', 'head', 'hand', 'airplane', 'trees-oak-orbit', 'faces-girl', 'faces-mixed', 'gas-chimney', 'gas-hose', 'approx-head']) {
  test(`${name}: File → Examples, then Play: the paper shows it moving`, async () => {
    const index = EXAMPLES.findIndex((e) => e.url.endsWith(`/${name}.inkbetween.json`));
    assert.ok(index >= 0, `${name} is in the File menu`);
    // A previous example is replaced: the studio asks (the first time it has nothing to ask).
    const accept = (d) => d.accept().catch(() => {});
    page.on('dialog', accept);
    await page.getByTestId('file-menu-button').click();
    await page.getByTestId(`file-example-${index}`).click();
    // The example is fetched, then opened: in camera view, at frame 0.
    await page.waitForFunction((n) => window.inkbetween.projectName() === n, name, { timeout: 15_000 });
    page.off('dialog', accept);
    await studio.settle();
    assert.ok(await studio.call((ib) => ib.cameraView()), 'opens in camera view');
    assert.equal(await studio.call((ib) => ib.frame()), 0);
    await page.getByTestId('tl-fps').selectOption('12');  // shots a screenshot's time apart land on different frames
    await page.getByTestId('tl-play').click();
    const shots = [];
    for (let i = 0; i < 3; i++) {
      await page.waitForTimeout(400);
      shots.push({ frame: await studio.call((ib) => ib.frame()), img: await studio.pixels() });
      if (process.env.INK_SHOTS) await page.screenshot({ path: `${process.env.INK_SHOTS}/${name}_${i}.png`, clip: studio.box });
    }
    await studio.call((ib) => ib.pause());
    for (const [i, s] of shots.entries()) {
      assert.ok(inkCount(s.img) > 400, `${name} shot ${i} (frame ${s.frame}): the paper shows the drawing, not blank`);
    }
    assert.ok(shots.some((s, i) => i > 0 && !samePixels(s.img, shots[i - 1].img)), `${name}: frames ${shots.map((s) => s.frame)} differ`);
    assert.deepEqual(studio.errors, []);
  });
}
