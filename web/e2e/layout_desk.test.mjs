// The desk layout at 1366x768 (a mouse or a desk tablet): the panel beside the paper with the
// tool's sections first and open, the rest closed headings; a heading's click remembered for
// that tool; the timeline shorter and folding away (button and T); the theme; all three surviving
// a reload; the sorting list titling every block of a part split by another part's curve.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { startStudio } from './support/studio_page.mjs';
import { cutOff, lowContrast, openExample, paperShare, shot } from './support/layout_checks.mjs';

let run, studio, page;
before(async () => { run = await startStudio({ width: 1366, height: 768 }); studio = run.studio; page = studio.page; });
after(() => run.close());

const layout = () => studio.call((ib) => ib.layoutState());
const order = (sections) => Object.keys(sections).filter((s) => sections[s]);

test('the desk layout: the panel docked, the timeline a short strip under the paper, nothing cut off', async () => {
  const s = await layout();
  assert.deepEqual([s.layout, s.panel, s.timeline], ['desk', 'open', 'open']);
  const timeline = await page.getByTestId('timeline').boundingBox();
  assert.ok(timeline.height <= 170, `the timeline is ${timeline.height} px of 768`);
  assert.deepEqual(await cutOff(studio), []);
  assert.deepEqual(await lowContrast(studio), []);
  const paper = await paperShare(studio);
  assert.ok(paper.height >= 500, `paper ${paper.width}x${paper.height}`);
  await shot(studio, 'layout-desk-1366x768-light');
});

test('a 1000 px desk window still shows the whole transport line and top bar, nothing scrolling', async () => {
  await page.setViewportSize({ width: 1000, height: 768 });
  try {
    await studio.settle();
    assert.equal((await layout()).layout, 'desk');
    assert.deepEqual(await cutOff(studio), []);
    // The onion skin's boxes keep their names for a screen reader and a tooltip.
    assert.equal(await page.getByTestId('onion-before').getAttribute('aria-label'), 'Onion frames before');
  } finally {
    await page.setViewportSize({ width: 1366, height: 768 });
    await studio.settle();
  }
});

test('each tool opens its own sections first: pen the brush, select the selection and models, pose the pose sections', async () => {
  let s = await layout();
  assert.deepEqual(order(s.sections), ['brush', 'drawing', 'fill']);
  assert.equal(Object.keys(s.sections)[0], 'brush');
  assert.equal(await page.getByTestId('model-new').isVisible(), false, 'Models is a closed heading for the pen');
  await page.keyboard.press('v'); await studio.settle();
  s = await layout();
  assert.deepEqual(order(s.sections), ['selection', 'models', 'sorting']);
  assert.equal(await page.getByTestId('model-new').isVisible(), true);
  await page.keyboard.press('o'); await studio.settle();
  s = await layout();
  assert.deepEqual(Object.keys(s.sections).slice(0, 2), ['bone-pose', 'pose']);
  await page.keyboard.press('e'); await studio.settle();
  assert.deepEqual(order((await layout()).sections), ['eraser']);
  await page.keyboard.press('p'); await studio.settle();
});

test('with a model on the paper the Pose section comes first, then the pen\'s', async () => {
  await openExample(studio, 1);
  await studio.call((ib) => ib.selectModel(ib.models()[0].id));
  await studio.settle();
  assert.deepEqual(order((await layout()).sections), ['pose', 'brush', 'drawing', 'fill']);
  await studio.call((ib) => ib.selectModel(''));
});

test('a heading click opens or closes its section for that tool only; the timeline folds by button and T; all survive a reload with the theme', async () => {
  await page.getByTestId('section-models').click();
  assert.equal(await page.getByTestId('model-new').isVisible(), true);
  await page.getByTestId('section-brush').click();
  assert.equal(await page.getByTestId('brush-opacity').isVisible(), false);
  await page.keyboard.press('v'); await studio.settle();
  assert.equal((await layout()).sections.brush, false, 'select does not open the brush');
  assert.equal((await layout()).sections.models, true);
  await page.getByTestId('section-models').click();
  assert.equal((await layout()).sections.models, false, 'closed for select');
  await page.keyboard.press('p'); await studio.settle();
  assert.equal((await layout()).sections.models, true, 'still open for the pen');

  const before = (await paperShare(studio)).height;
  await page.getByTestId('tl-toggle').click();
  assert.equal((await layout()).timeline, 'closed');
  await studio.settle();
  const folded = await paperShare(studio);
  assert.ok(folded.height > before + 100, `the paper grew from ${before} to ${folded.height} px`);
  assert.equal(await page.getByTestId('tl-play').isVisible(), true, 'play stays on the folded timeline');
  assert.equal(await page.getByTestId('tl-scrub').isVisible(), true, 'the scrub bar replaces the ruler');
  await page.keyboard.press('t');
  assert.equal((await layout()).timeline, 'open');
  await page.keyboard.press('t');
  await page.getByTestId('theme-toggle').click();
  await page.getByTestId('panel-toggle').click();
  assert.equal((await layout()).panel, 'closed');
  assert.equal((await paperShare(studio)).width, 1366 - 52, 'the hidden panel gives its width to the paper');
  await page.getByTestId('panel-toggle').click();

  await studio.reload();
  const s = await layout();
  assert.deepEqual([s.theme, s.timeline, s.panel], ['dark', 'closed', 'open']);
  assert.equal(s.sections.models, true);
  assert.equal(s.sections.brush, false);
  await page.keyboard.press('v'); await studio.settle();
  assert.equal((await layout()).sections.models, false);
  await page.keyboard.press('p'); await studio.settle();
  assert.deepEqual(await lowContrast(studio), [], 'dark chrome contrast');
  await shot(studio, 'layout-desk-1366x768-dark-folded');
  await page.keyboard.press('t');
  await shot(studio, 'layout-desk-1366x768-dark');
});

test('the sorting order titles each block of a part whose curves another part\'s curve splits', async () => {
  await openExample(studio, 1);
  // A roof curve between two of the front's in the first extreme's drawing order (as a file may
  // hold it): the front's curves are split into two blocks.
  const split = await studio.call((ib) => {
    const project = ib.getProject();
    const m = project.models[0];
    const e = m.extremes[0];
    const front = m.parts.find((p) => p.id === 'front').curves;
    const roof = e.curves.find((c) => c.id === 'roof-left');
    const rest = e.curves.filter((c) => c !== roof);
    const at = rest.findIndex((c) => c.id === front[0]) + 1;
    e.curves = [...rest.slice(0, at), roof, ...rest.slice(at)];
    const r = ib.loadProject(project);
    ib.editExtreme(e.id);
    return { ok: r.ok, error: r.error, order: ib.sortingOrder().curves.map((c) => [c.id, c.partId]) };
  });
  assert.ok(split.ok, split.error);
  const ids = { parts: [{ id: 'front', name: 'front' }] };
  const first = [null, 'front'];
  await page.keyboard.press('v'); await studio.settle();
  await studio.settle();
  const titles = await page.evaluate(() => [...document.querySelectorAll('[data-testid="sorting-order"] .sort-block')]
    .map((b) => b.querySelector(':scope > .sort-title')?.textContent ?? null));
  assert.ok(titles.length >= 3, `blocks: ${JSON.stringify(titles)}`);
  assert.ok(titles.every((t) => t), `every block has a title: ${JSON.stringify(titles)}`);
  const name = ids.parts.find((p) => p.id === first[1]).name;
  assert.equal(titles.filter((t) => t === name).length, 2, `${name} titles both of its blocks`);
  await page.getByTestId('sorting-order').screenshot({ path: `${process.env.INK_SHOTS ?? '/tmp/inkbetween-shots'}/layout-sorting-split.png` });
  await page.keyboard.press('p'); await studio.settle();
});
