// Undo/redo, saving and reopening, autosave restore, and a broken file refused with a message
// while the drawing stays exactly as it was.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { inkCount, line, samePixels, startStudio } from './support/studio_page.mjs';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

test('undo removes the last stroke from the paper, redo brings it back', async () => {
  await studio.call((ib) => ib.newProject());
  await studio.stroke(line([100, 100], [400, 120], 40, 0.7));
  await studio.stroke(line([100, 300], [400, 320], 40, 0.7));
  const both = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 2);
  assert.ok(inkCount(both, 100, 290, 400, 330) > 200);

  await studio.page.keyboard.press('Control+z');
  const one = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 1);
  assert.equal(inkCount(one, 100, 290, 400, 330), 0, 'the second stroke is gone');
  assert.ok(inkCount(one, 100, 90, 400, 130) > 200, 'the first stays');

  await studio.page.keyboard.press('Control+Shift+Z');
  const again = await studio.pixels();
  assert.equal((await studio.stats()).strokes, 2);
  assert.ok(samePixels(again, both), 'redo restores the same pixels');

  await studio.page.getByTestId('undo').click();
  assert.equal((await studio.stats()).strokes, 1);
  await studio.page.getByTestId('redo').click();
  assert.equal((await studio.stats()).strokes, 2);
});

test('a broken file is refused with a message and the drawing stays intact', async () => {
  const before = await studio.pixels();
  const project = await studio.call((ib) => ib.getProject());
  for (const bad of ['{"format": "inkbetween", "version": 1, "strokes": [', { format: 'inkbetween', version: 999 }]) {
    const r = await studio.call((ib, text) => ib.loadProject(text), bad);
    assert.equal(r.ok, false);
    assert.ok(r.error.length > 0);
    const shown = await studio.page.getByTestId('status').textContent();
    assert.ok(shown.includes(r.error), `the status line shows the reason: ${shown}`);
    assert.equal(await studio.page.getByTestId('status').getAttribute('data-kind'), 'error');
    assert.ok(samePixels(await studio.pixels(), before), 'pixels unchanged');
    assert.deepEqual(await studio.call((ib) => ib.getProject()), project, 'project unchanged');
  }
});

test('a broken file opened through the file picker is refused the same way', async () => {
  const before = await studio.pixels();
  // The drawing holds work, so the studio asks first; the animator says yes.
  let asked = '';
  studio.page.once('dialog', (d) => { asked = d.message(); d.accept(); });
  await studio.page.getByTestId('file-input').setInputFiles({
    name: 'broken.inkbetween.json', mimeType: 'application/json', buffer: Buffer.from('{"format": 12}'),
  });
  await studio.page.waitForFunction(() => document.querySelector('[data-testid="status"]').dataset.kind === 'error');
  const shown = await studio.page.getByTestId('status').textContent();
  assert.match(shown, /broken\.inkbetween\.json/);
  assert.match(asked, /Open “broken\.inkbetween\.json”/);
  assert.ok(samePixels(await studio.pixels(), before));
});

test('New, Open and the examples ask before replacing work, judged by the whole project', async () => {
  const page = studio.page;
  const menu = async (id) => { await page.getByTestId('file-menu-button').click(); await page.getByTestId(id).click(); };
  const asked = [];
  let answer = false;
  const onDialog = (d) => { asked.push(d.message()); answer ? d.accept() : d.dismiss(); };
  page.on('dialog', onDialog);
  try {
    // A model made of the only stroke: no sketch strokes are left, but the project holds work.
    await studio.call((ib) => ib.newProject());
    await studio.stroke(line([120, 120], [420, 160], 30, 0.6));
    await studio.call((ib) => { ib.selectAll(); ib.createModel('figure'); });
    assert.equal(await studio.call((ib) => ib.models().length), 1);
    assert.equal((await studio.stats()).strokes, 0, 'no sketch strokes');
    const project = await studio.call((ib) => ib.projectText());

    await menu('file-new');
    await menu('file-example-0');
    await studio.settle();
    assert.equal(asked.length, 2, 'New and the example both asked');
    assert.match(asked[0], /new project/i);
    assert.match(asked[1], /example/i);
    assert.equal(await studio.call((ib) => ib.projectText()), project, 'said no: the project is kept as it was');

    answer = true;
    await menu('file-new');
    assert.equal(asked.length, 3);
    assert.equal(await studio.call((ib) => ib.models().length), 0, 'said yes: a new project');
    await menu('file-new');
    assert.equal(asked.length, 3, 'a blank project is replaced without asking');
  } finally {
    page.off('dialog', onDialog);
  }
});

test('Save writes the core\'s text as it is (its layout kept), and it opens again as the same project', async () => {
  const page = studio.page;
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([100, 100], [400, 140], 30, 0.7));
  await studio.stroke(line([100, 200], [400, 240], 30, 0.7));
  // The figures line is written a few times a second and catches up after the last frame,
  // with no frame drawn to push it.
  await page.waitForFunction(() => /^2 strokes/.test(document.querySelector('[data-testid="stats"]').textContent),
    null, { timeout: 2000 });
  const text = await studio.call((ib) => ib.projectText());
  assert.equal(JSON.parse(text).strokes.length, 2);
  assert.ok(text.split('\n').length > 2, 'the core writes strokes on lines of their own');
  // The download path (the File System Access picker cannot be answered in a headless test).
  await page.evaluate(() => { window.showSaveFilePicker = undefined; });
  const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
  const saved = readFileSync(await download.path(), 'utf8');
  assert.equal(saved, text);
  assert.match(download.suggestedFilename(), /\.inkbetween\.json$/);
  await studio.call((ib) => ib.newProject());
  assert.deepEqual(await studio.call((ib, t) => ib.loadProject(t), saved), { ok: true });
  assert.equal(await studio.call((ib) => ib.projectText()), text);
});

test('getProject() loads back into a new page as the same drawing', async () => {
  const project = await studio.call((ib) => ib.getProject());
  const pixels = await studio.pixels();
  assert.equal(project.format, 'inkbetween');
  await studio.call((ib) => ib.newProject());
  assert.equal(inkCount(await studio.pixels()), 0);
  assert.deepEqual(await studio.call((ib, p) => ib.loadProject(p), project), { ok: true });
  assert.ok(samePixels(await studio.pixels(), pixels));
});

test('reopening the page restores the autosaved drawing', async () => {
  const project = await studio.call((ib) => ib.getProject());
  const pixels = await studio.pixels();
  // Autosave is debounced after the last change; wait for it rather than forcing it.
  await studio.page.waitForFunction(() => !window.inkbetween.autosavePending(), null, { timeout: 5000 });
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.deepEqual(await studio.call((ib) => ib.getProject()), project);
  assert.ok(samePixels(await studio.pixels(), pixels));
  assert.match(await studio.page.getByTestId('status').textContent(), /Restored/);
});
