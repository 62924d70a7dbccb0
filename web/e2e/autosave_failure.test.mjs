// An autosave that cannot be opened is never lost: it is set aside under its own key, the
// reason is shown with a way to download it, the studio starts empty, and later autosaves of
// new work do not overwrite it. That holds for an earlier page's whole text ("current") and for
// a record set that does not make a project. A write that fails is reported.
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
  const current = await studio.call((ib) => ib.autosavedText());
  assert.equal(JSON.parse(current).strokes.length, 1, 'the new drawing is autosaved apart');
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

/// Every key of the page's autosave store.
function keys() {
  return studio.page.evaluate(() => new Promise((resolve, reject) => {
    const open = indexedDB.open('inkbetween', 1);
    open.onerror = () => reject(open.error);
    open.onsuccess = () => {
      const req = open.result.transaction('autosave').objectStore('autosave').getAllKeys();
      req.onsuccess = () => { open.result.close(); resolve(req.result); };
      req.onerror = () => reject(req.error);
    };
  }));
}

test('a record set that does not make a project is set aside as its records, and new work is autosaved apart', async () => {
  await studio.call((ib) => ib.newProject());
  await studio.stroke(line([100, 100], [400, 140], 40, 0.7));
  await autosaved();
  const { epoch } = await stored('records-owner');
  await store(`record:${epoch}:strokes:0`, '["s1", "s404"]');
  const before = new Set(await keys());
  await studio.reload();

  const status = studio.page.getByTestId('status');
  assert.equal(await status.getAttribute('data-kind'), 'error');
  assert.match(await status.textContent(), /could not be opened: its records do not make a project \(the record "strokes:0" names s404, which has no record\)/);
  const keptAt = (await keys()).find((k) => String(k).startsWith('autosave-unreadable') && !before.has(k));
  assert.ok(keptAt, 'kept under a key of its own');
  const kept = JSON.parse((await stored(keptAt)).text);
  assert.equal(kept['strokes:0'], '["s1", "s404"]', 'the records as they were stored');
  assert.ok(kept.head && kept['stroke:s1'], 'every record is kept');
  assert.equal((await studio.call((ib) => ib.getProject())).strokes.length, 0, 'the studio starts empty');

  await studio.stroke(line([100, 300], [400, 340], 40, 0.7));
  await autosaved();
  assert.equal(await studio.call((ib) => ib.autosavedText()), await studio.call((ib) => ib.projectText()));
  assert.equal(JSON.parse((await stored(keptAt)).text)['strokes:0'], '["s1", "s404"]', 'still kept');
});

test('a write the browser refuses is reported, and the next that works says so and stores everything', async () => {
  await studio.call(() => {
    window.realPut = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = () => { throw new DOMException('no room', 'QuotaExceededError'); };
  });
  await studio.stroke(line([100, 400], [400, 440], 40, 0.7));
  await autosaved();
  assert.match(await studio.textMatching('status', /Autosave failed/), /Autosave failed: the browser’s storage is full\. .*save the project to a file/);
  assert.equal(await studio.page.getByTestId('status').getAttribute('data-kind'), 'error');
  await studio.call(() => { IDBObjectStore.prototype.put = window.realPut; });
  await studio.stroke(line([100, 500], [400, 540], 40, 0.7));
  await autosaved();
  assert.match(await studio.textMatching('status', /Autosave works again/), /Autosave works again/);
  assert.equal(await studio.call((ib) => ib.autosavedText()), await studio.call((ib) => ib.projectText()),
    'the stroke of the failed write is stored with the next');
});
