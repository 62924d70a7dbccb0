// The phone layout at 390x844 and 844x390: the paper shows, play and the scrub bar are within
// reach of a thumb and play the animation, nothing in the bars is cut off, the panel is a drawer;
// screenshots in both themes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { startStudio, differingPixels } from './support/studio_page.mjs';
import { cutOff, drawerOpened, lowContrast, openExample, paperShare, remeasure, shot, smallTargets } from './support/layout_checks.mjs';

const SIZES = [[390, 844], [844, 390]];
const runs = new Map();

before(async () => {
  for (const [w, h] of SIZES) runs.set(`${w}x${h}`, await startStudio({ width: w, height: h, hasTouch: true }));
});
after(async () => { for (const run of runs.values()) await run.close(); });

for (const [w, h] of SIZES) {
  const size = `${w}x${h}`;
  test(`${size} phone: the paper shows, nothing in the bars is cut off, the controls are finger-sized`, async () => {
    const { studio } = runs.get(size);
    const state = await studio.call((ib) => ib.layoutState());
    assert.deepEqual([state.layout, state.panel, state.timeline], ['phone', 'closed', 'closed']);
    const paper = await paperShare(studio);
    assert.ok(paper.share >= 0.6, `paper ${paper.width}x${paper.height} is ${(paper.share * 100).toFixed(1)}% of ${size}`);
    assert.deepEqual(await cutOff(studio), []);
    assert.deepEqual(await smallTargets(studio, '.topbar, .tl-transport'), []);
    for (const id of ['tl-play', 'tl-scrub', 'tl-prev-frame', 'tl-next-frame', 'panel-toggle', 'file-menu-button']) {
      assert.equal(await studio.page.getByTestId(id).isVisible(), true, `${id} is shown`);
    }
  });

  test(`${size} phone: an example plays from the play button and the scrub bar goes to a frame`, async () => {
    const { studio } = runs.get(size);
    const page = studio.page;
    await openExample(studio, 1);
    await remeasure(studio);
    await studio.call((ib) => ib.goToFrame(0));
    const first = await studio.pixels();
    await page.getByTestId('tl-play').tap();
    await page.waitForFunction(() => window.inkbetween.frame() >= 6, null, { timeout: 15000 });
    await page.getByTestId('tl-play').tap();
    assert.equal(await studio.call((ib) => ib.playing()), false);
    assert.ok(differingPixels(first, await studio.pixels()) > 200, 'the paper shows another frame');
    await shot(studio, `layout-phone-${size}-light`);

    const bar = await page.getByTestId('tl-scrub').boundingBox();
    await page.touchscreen.tap(bar.x + bar.width * 0.75, bar.y + bar.height / 2);
    const frames = await studio.call((ib) => ib.timeline().frameCount);
    const f = await studio.call((ib) => ib.frame());
    assert.ok(Math.abs(f - 0.75 * (frames - 1)) <= frames * 0.08, `the scrub bar's tap at 3/4 went to frame ${f} of ${frames}`);
  });

  test(`${size} phone: the panel drawer opens and closes; the dark theme keeps the paper white`, async () => {
    const { studio } = runs.get(size);
    const page = studio.page;
    await page.getByTestId('panel-toggle').tap();
    await drawerOpened(page);
    const drawer = await page.getByTestId('panel').boundingBox();
    assert.ok(drawer.x >= 0 && drawer.x + drawer.width <= w + 0.5, `the drawer ${drawer.x}+${drawer.width} is inside the window`);
    await shot(studio, `layout-phone-${size}-drawer-light`);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !window.inkbetween.layoutState().drawerOpen);
    await page.getByTestId('theme-toggle').tap();
    assert.deepEqual(await lowContrast(studio), []);
    await shot(studio, `layout-phone-${size}-dark`);
    await page.getByTestId('tl-toggle').tap();
    // 390 px high leave the rail less than its seven tools' height: there it scrolls.
    assert.deepEqual(await cutOff(studio, { railScrolls: h < 500 }), [], 'the timeline shown: nothing cut off');
    await shot(studio, `layout-phone-${size}-dark-timeline`);
    await page.getByTestId('tl-toggle').tap();
  });
}
