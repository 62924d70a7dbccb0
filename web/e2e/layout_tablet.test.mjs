// Tablet layouts (a touch screen: its main pointer is coarse) at 1024x768, 1366x1024 and 768x1024:
// the paper takes at least 75% of the screen, the panel is a drawer (the Panel button opens it, a
// tap outside or Escape closes it, and that tap draws nothing), every control in the bars and the
// drawer is a 32 px target, nothing is cut off, a pen stroke draws, in both themes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { startStudio } from './support/studio_page.mjs';
import { cutOff, drawerOpened, lowContrast, paperShare, remeasure, shot, smallTargets } from './support/layout_checks.mjs';

const SIZES = [[1024, 768], [1366, 1024], [768, 1024]];
const runs = new Map();

before(async () => {
  for (const [w, h] of SIZES) runs.set(`${w}x${h}`, await startStudio({ width: w, height: h, hasTouch: true }));
});
after(async () => { for (const run of runs.values()) await run.close(); });

const strokes = (studio) => studio.call((ib) => ib.stats().strokes);

for (const [w, h] of SIZES) {
  const size = `${w}x${h}`;
  test(`${size} tablet: the paper is at least 75% of the screen, the panel a closed drawer`, async () => {
    const { studio } = runs.get(size);
    const state = await studio.call((ib) => ib.layoutState());
    assert.equal(state.layout, 'tablet');
    assert.equal(state.panel, 'closed');
    assert.equal(state.timeline, 'closed', 'the timeline is its transport line by default');
    const paper = await paperShare(studio);
    assert.ok(paper.share >= 0.75, `paper ${paper.width}x${paper.height} is ${(paper.share * 100).toFixed(1)}% of ${size}`);
    assert.deepEqual(await cutOff(studio), []);
    assert.deepEqual(await smallTargets(studio, '.topbar, .toolrail, .tl-transport'), []);
  });

  test(`${size} tablet: a pen stroke draws on the paper`, async () => {
    const { studio } = runs.get(size);
    const box = await remeasure(studio);
    const before = await strokes(studio);
    const y = box.height * 0.5;
    await studio.stroke(Array.from({ length: 24 }, (_, i) => ({ x: box.width * (0.3 + i * 0.015), y: y + Math.sin(i / 4) * 30, pressure: 0.6 })));
    await studio.settle();
    assert.equal(await strokes(studio), before + 1);
  });

  test(`${size} tablet: the drawer opens from the Panel button, closes on a tap outside (drawing nothing) and on Escape`, async () => {
    const { studio } = runs.get(size);
    const page = studio.page;
    await page.getByTestId('panel-toggle').tap();
    await drawerOpened(page);
    const drawer = await page.getByTestId('panel').boundingBox();
    assert.ok(Math.abs(drawer.x + drawer.width - w) < 1, 'the drawer lies along the right edge');
    assert.ok(drawer.width <= 340 && drawer.width >= 300, `drawer width ${drawer.width}`);
    await page.waitForTimeout(250);
    assert.deepEqual(await smallTargets(studio, '.panel'), [], 'the drawer\'s controls are 32 px targets');
    // The pen's section is first and open; Models is a closed heading further down.
    const sections = (await studio.call((ib) => ib.layoutState())).sections;
    assert.equal(Object.keys(sections)[0], 'brush');
    assert.equal(sections.brush, true);
    assert.equal(sections.models, false);
    await shot(studio, `layout-tablet-${size}-drawer-light`);

    const before = await strokes(studio);
    const paper = await page.getByTestId('canvas').boundingBox();
    await page.touchscreen.tap(paper.x + 40, paper.y + paper.height / 2);
    await page.waitForFunction(() => !window.inkbetween.layoutState().drawerOpen);
    assert.equal(await strokes(studio), before, 'the tap that closed the drawer drew nothing');
    await page.getByTestId('panel').waitFor({ state: 'hidden', timeout: 2000 });  // slid away

    await page.getByTestId('panel-toggle').tap();
    await drawerOpened(page);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !window.inkbetween.layoutState().drawerOpen);
    // Escape while typing in one of the drawer's fields closes it too.
    await page.getByTestId('panel-toggle').tap();
    await drawerOpened(page);
    await page.getByTestId('render-quality').focus();
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !window.inkbetween.layoutState().drawerOpen);
  });

  test(`${size} tablet: dark theme, the chrome readable and the paper still white`, async () => {
    const { studio } = runs.get(size);
    const page = studio.page;
    assert.deepEqual(await lowContrast(studio), [], 'light chrome contrast');
    await page.getByTestId('theme-toggle').tap();
    assert.equal((await studio.call((ib) => ib.layoutState())).theme, 'dark');
    await studio.settle();
    const px = await studio.pixels();
    const corner = [...px.data.slice(0, 3)];
    assert.deepEqual(corner, [255, 255, 255], 'the paper is paper-coloured in the dark theme');
    assert.deepEqual(await lowContrast(studio), [], 'dark chrome contrast');
    await shot(studio, `layout-tablet-${size}-dark`);
    await page.getByTestId('panel-toggle').tap();
    await drawerOpened(page);
    assert.deepEqual(await lowContrast(studio), [], 'dark drawer contrast');
    await shot(studio, `layout-tablet-${size}-drawer-dark`);
    await page.keyboard.press('Escape');
    await page.getByTestId('theme-toggle').tap();
    await shot(studio, `layout-tablet-${size}-light`);
  });
}
