// Export throughput in the real browser (headless Chromium, software GL, as CI runs it): frames
// per second rendered and encoded, for the shipped house example, PNG frames (each rendered and
// encoded by the browser's PNG encoder, zipped stored) and WebM (VP9 over WebCodecs), at
// 1280x720 and 1920x1080; and the page's start-up (module loaded, autosave restored, first frame
// drawn), which the encoders must not slow: they load on the first export. Budget (issue 12):
// >= 12 frames/s at 1280x720 for PNG and WebM. Run by `scripts/bench export`; figures as JSON lines.
import { readFileSync } from 'node:fs';

import { startStudio } from '../web/e2e/support/studio_page.mjs';

const FRAMES = 48;
const run = await startStudio({ width: 1200, height: 900 });
const { studio } = run;
const page = studio.page;
const figure = (name, value, unit, note) => console.log(JSON.stringify({ kernel: 'browser-export', name, value: +value.toFixed(2), unit, note }));

try {
  // Start-up: a reload of the page, measured from navigation start to ready, median of 5.
  const startups = [];
  for (let i = 0; i < 5; ++i) {
    await page.reload();
    startups.push(await page.evaluate(async () => { await window.inkbetween.ready; return performance.now(); }));
  }
  startups.sort((a, b) => a - b);
  const vendor = await page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.includes('/vendor/')).length);
  figure('page ready (reload)', startups[2], 'ms', `median of 5; encoder files fetched at start-up: ${vendor}`);

  const house = readFileSync(new URL('../public/examples/house.inkbetween.json', import.meta.url), 'utf8');
  await studio.call((ib, t) => ib.loadProject(t), house);
  for (const [w, h] of [[1280, 720], [1920, 1080]]) {
    await studio.call((ib, s) => ib.setOutput(s), { width: w, height: h });
    for (const format of ['png-zip', 'webm']) {
      // The first run loads the encoder and warms the caches; the figure is the best of the next two.
      let best = Infinity;
      for (let k = 0; k < 3; ++k) {
        const ms = await studio.call(async (ib, x) => {
          const t = performance.now();
          const r = await ib.exportFile({ format: x.format, frames: `0-${x.frames - 1}` });
          if (!r.ok) throw new Error(r.error);
          return performance.now() - t;
        }, { format, frames: FRAMES });
        if (k > 0) best = Math.min(best, ms);
      }
      figure(`${format === 'webm' ? 'WebM' : 'PNG'} ${w}x${h}`, (FRAMES * 1000) / best, 'frames/s',
        `house, ${FRAMES} frames rendered and encoded, best of 2 after a warm-up; ${(best / FRAMES).toFixed(1)} ms a frame`);
    }
  }
} finally {
  await run.close();
}
