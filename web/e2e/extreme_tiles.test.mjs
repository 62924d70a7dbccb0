// All extremes side by side in the browser (dissertation 5.3.3, docs/approximate-3d.md): the
// moon example opened, its model selected and the toggle pressed, both extremes show in tiles;
// a pen stroke of paint in the first tile lands on the moon in the first extreme, and the second
// tile shows it at once, where that extreme turns it; the toggle again, one extreme as before.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLES } from '../src/project_files.js';
import { line, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio({ width: 1280, height: 800 }); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

/// Pixels of a box that are the paint's green (no colour of the moon's palette is).
function greenIn(img, { left, top, right, bottom }) {
  let n = 0;
  for (let y = Math.max(0, top | 0); y < Math.min(img.height, bottom); y++)
    for (let x = Math.max(0, left | 0); x < Math.min(img.width, right); x++) {
      const o = (y * img.width + x) * 4, [r, g, b] = [img.data[o], img.data[o + 1], img.data[o + 2]];
      if (g > 120 && g - r > 60 && g - b > 60) n++;
    }
  return n;
}

test('the moon in two tiles: paint laid with the pen in the first shows in the second at once', async () => {
  const index = EXAMPLES.findIndex((e) => e.url.endsWith('/approx-moon.inkbetween.json'));
  assert.ok(index >= 0, 'the moon is an example');
  await studio.call((ib, i) => ib.openExample(i), index);
  await page.waitForFunction(() => window.inkbetween.projectName() === 'approx-moon', null, { timeout: 15_000 });
  await studio.call((ib) => ib.selectModel('approx-moon'));
  await page.getByTestId('extreme-tiles').click();
  await studio.settle();
  assert.equal(await page.getByTestId('extreme-tiles').getAttribute('aria-pressed'), 'true');
  const tiles = await studio.call((ib) => ib.extremeTileInfo());
  assert.deepEqual(tiles.map((t) => t.extremeId), ['e1', 'e2']);
  assert.ok(tiles[0].right <= tiles[1].left, 'side by side');
  const before = await studio.pixels();
  assert.equal(greenIn(before, tiles[1]), 0, 'no green paint yet');

  await studio.call((ib) => ib.setBrush({ color: '#10c020', minWidth: 10, maxWidth: 12 }));
  await studio.call((ib) => ib.setApproxMode('paint'));
  // Across the moon's middle (model px 560..720 at y 360) in the first tile.
  const at = (x, y) => [tiles[0].originX + tiles[0].scale * x, tiles[0].originY + tiles[0].scale * y];
  await studio.stroke(line(at(560, 350), at(720, 370), 40));
  const info = await studio.call((ib) => ib.approxInfo('approx-moon'));
  const painted = info.paint.filter((p) => !p.id.startsWith('dots-'));
  assert.equal(painted.length, 1, 'one new paint stroke');
  assert.ok(painted[0].particles > 10, `${painted[0].particles} particles`);
  const after = await studio.pixels();
  assert.ok(greenIn(after, tiles[0]) > 100, 'the paint shows in the tile it was laid in');
  assert.ok(greenIn(after, tiles[1]) > 50, 'and at once in the other extreme\'s tile');
  if (process.env.INK_SHOTS) await page.screenshot({ path: `${process.env.INK_SHOTS}/extreme_tiles.png`, clip: studio.box });

  await page.getByTestId('extreme-tiles').click();
  await studio.settle();
  assert.equal(await studio.call((ib) => ib.extremeTilesOn()), false);
  assert.deepEqual(await studio.call((ib) => ib.extremeTileInfo()), []);
  assert.deepEqual(studio.errors, []);
});
