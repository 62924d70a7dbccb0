// An autosave that cannot be opened is never lost: it is set aside under its own key, the
// reason is shown with a way to download it, the studio starts empty, and later autosaves of
// new work do not overwrite it.
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';

import { line, startStudio } from './support/studio_page.mjs';

const BROKEN = '{"format": "inkbetween", "version": 1, "name": "cut short", "strokes": [{"id": "s1", "points": [';

let run, studio;
before(async () => { run = await startStudio(); studio = run.studio; });
after(async () => { await run?.close(); });

/// The record stored under `key` in the page's autosave store, as web/src/autosave.js keeps it.
function stored(key) {
  return studio.page.evaluate((k) => new Promise((resolve, reject) => {
    const open = indexedDB.open('inkbetween', 1);
    open.onupgradeneeded = () => open.result.createObjectStore('autosave');
    open.onerror = () => reject(open.error);
    open.onsuccess = () => {
      const req = open.result.transaction('autosave').objectStore('autosave').get(k);
      req.onsuccess = () => { open.result.close(); resolve(req.result ?? null); };
      req.onerror = () => reject(req.error);
    };
  }), key);
}

function store(key, record) {
  return studio.page.evaluate(([k, r]) => new Promise((resolve, reject) => {
    const open = indexedDB.open('inkbetween', 1);
    open.onupgradeneeded = () => open.result.createObjectStore('autosave');
    open.onerror = () => reject(open.error);
    open.onsuccess = () => {
      const tx = open.result.transaction('autosave', 'readwrite');
      tx.objectStore('autosave').put(r, k);
      tx.oncomplete = () => { open.result.close(); resolve(); };
      tx.onerror = () => reject(tx.error);
    };
  }), [key, record]);
}

async function autosaved() {
  await studio.page.waitForFunction(() => !window.inkbetween.autosavePending(), null, { timeout: 5000 });
  await studio.call((ib) => ib.autosaveNow());
}

test('an unreadable autosave is shown as an error, kept, and downloadable after new work is autosaved', async () => {
  // Nothing else may autosave while the broken record is put in place.
  await studio.call((ib) => ib.newProject());
  await autosaved();
  await store('current', { text: BROKEN, name: 'cut short', savedAt: 1 });
  await studio.reload();

  const status = studio.page.getByTestId('status');
  assert.equal(await status.getAttribute('data-kind'), 'error');
  const shown = await status.textContent();
  assert.match(shown, /could not be opened/);
  assert.doesNotMatch(shown, /Restored/);
  assert.equal((await studio.call((ib) => ib.getProject())).strokes.length, 0, 'the studio starts empty');

  await studio.stroke(line([100, 100], [400, 140], 40, 0.7));
  await autosaved();
  assert.deepEqual(await stored('autosave-unreadable'), { text: BROKEN, name: 'cut short', savedAt: 1 });
  const current = await stored('current');
  assert.equal(JSON.parse(current.text).strokes.length, 1, 'the new drawing is autosaved apart');
  assert.doesNotMatch(await status.textContent(), /Restored/);

  const [download] = await Promise.all([
    studio.page.waitForEvent('download'),
    studio.page.getByTestId('autosave-download-unreadable').click(),
  ]);
  assert.equal(readFileSync(await download.path(), 'utf8'), BROKEN);
});

test('the next opening restores the new drawing and still keeps the unreadable one', async () => {
  await studio.reload();
  assert.match(await studio.page.getByTestId('status').textContent(), /Restored/);
  assert.equal((await studio.call((ib) => ib.getProject())).strokes.length, 1);
  assert.equal((await stored('autosave-unreadable')).text, BROKEN);
});

test('a second unreadable autosave is kept beside the first, not over it', async () => {
  const other = `${BROKEN}{"x": `;
  await store('current', { text: other, name: 'second', savedAt: 2 });
  await studio.reload();
  assert.equal(await studio.page.getByTestId('status').getAttribute('data-kind'), 'error');
  assert.equal((await stored('autosave-unreadable')).text, BROKEN);
  assert.equal((await stored('autosave-unreadable-2')).text, other);
  assert.equal(await stored('current'), null, 'the unreadable text left autosave’s key');
});
