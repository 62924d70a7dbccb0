// The studio after its first load works without the network: the service worker serves the
// page, its modules, the wasm module and the examples from its cache; drawing, saving into the
// autosave and exporting work offline.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio(); studio = run.studio; page = studio.page; });
after(async () => { await page?.context().setOffline(false); await run?.close(); });

test('after the first load the studio starts, draws, opens an example and exports offline', async () => {
  const ready = await studio.call((ib) => ib.offlineReady());
  assert.equal(ready.error, undefined, ready.error);
  assert.ok(ready.cached > 20, `the page's files are cached (${ready.cached})`);
  assert.equal(typeof ready.persisted, 'boolean');
  await page.context().setOffline(true);
  // The network is really gone: a file the worker never cached cannot be fetched.
  assert.equal(await page.evaluate(() => fetch(`/never-cached-${Date.now()}.txt`).then(() => 'fetched', () => 'failed')), 'failed');
  await studio.reload();
  assert.ok(await page.evaluate(() => navigator.serviceWorker.controller !== null), 'served by the worker');
  await studio.call((ib) => { ib.newProject(); ib.setTool('pen'); });
  await studio.stroke(line([100, 100], [300, 160], 30, 0.6));
  assert.equal(await studio.call((ib) => ib.getProject().strokes.length), 1, 'drawing works offline');
  const opened = await studio.call((ib) => ib.openExample(1));
  assert.ok(opened.ok, `an example opens offline: ${opened.error}`);
  const exported = await studio.call((ib) => ib.exportFile({ format: 'gif', frames: '0-1' }));
  assert.ok(exported.ok, `export works offline (its encoder from the cache): ${exported.error}`);
  assert.deepEqual(studio.errors, []);
  await page.context().setOffline(false);
});
