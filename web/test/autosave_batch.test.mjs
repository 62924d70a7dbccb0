// The autosave's pending changes (web/src/autosave_batch.js) and who writes it
// (web/src/autosave_owner.js, with a stand-in for navigator.locks).
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { PendingChanges } from '../src/autosave_batch.js';
import { AutosaveOwner } from '../src/autosave_owner.js';

const changes = (stamp, records = {}, removed = [], replaceAll = false) => ({
  stamp, replaceAll, removed, records: Object.entries(records).map(([key, text]) => ({ key, text })),
});

test('changes merged while a write is under way keep each record’s latest text once', () => {
  const p = new PendingChanges();
  assert.ok(p.empty);
  p.add(changes(3, { head: 'h1', 'stroke:s1': 'a' }));
  p.add(changes(4, { head: 'h2', 'stroke:s2': 'b' }));
  const batch = p.take();
  assert.equal(batch.stamp, 4);
  assert.equal(batch.replaceAll, false);
  assert.deepEqual([...batch.records], [['head', 'h2'], ['stroke:s1', 'a'], ['stroke:s2', 'b']]);
  assert.ok(p.empty, 'nothing waits after take');
});

test('a record removed then put back is written, and one written then removed is deleted', () => {
  const p = new PendingChanges();
  p.add(changes(5, {}, ['stroke:s1']));
  p.add(changes(6, { 'stroke:s1': 'back' }));
  p.add(changes(7, { 'stroke:s2': 'new' }));
  p.add(changes(8, {}, ['stroke:s2']));
  const batch = p.take();
  assert.deepEqual([...batch.records], [['stroke:s1', 'back']]);
  assert.deepEqual([...batch.removed], ['stroke:s2']);
});

test('replacing every record drops what waited, and later changes join the replacement', () => {
  const p = new PendingChanges();
  p.add(changes(2, { 'stroke:s1': 'old' }, ['stroke:s9']));
  p.add(changes(3, { head: 'h', strokes: '[]' }, [], true));
  p.add(changes(4, { 'stroke:s3': 'c' }, ['stroke:s4']));
  const batch = p.take();
  assert.equal(batch.replaceAll, true);
  assert.deepEqual([...batch.records], [['head', 'h'], ['strokes', '[]'], ['stroke:s3', 'c']]);
  assert.deepEqual([...batch.removed], [], 'the store is emptied first: nothing to delete');
});

// navigator.locks for one lock name: request(name, options, callback), ifAvailable/steal/signal.
function fakeLocks() {
  let holder = null;
  const waiting = [];
  const grant = (entry) => {
    holder = entry;
    Promise.resolve(entry.callback({ name: 'lock' })).then(entry.resolve, entry.reject).finally(() => {
      if (holder === entry) { holder = null; const next = waiting.shift(); if (next) grant(next); }
    });
  };
  return {
    request(name, options, callback) {
      return new Promise((resolve, reject) => {
        const entry = { callback, resolve, reject };
        if (options.steal && holder) {
          const old = holder;
          holder = null;
          old.reject(new DOMException('stolen', 'AbortError'));
        }
        if (!holder) { grant(entry); return; }
        waiting.push(entry);
        options.signal?.addEventListener('abort', () => {
          const i = waiting.indexOf(entry);
          if (i >= 0) { waiting.splice(i, 1); reject(options.signal.reason); }
        });
      });
    },
  };
}

test('the first tab writes, a second is told another holds it, and Take over moves it', async () => {
  const locks = fakeLocks();
  const seen = { a: [], b: [] };
  const a = new AutosaveOwner((s) => seen.a.push(s), locks, 50);
  const b = new AutosaveOwner((s) => seen.b.push(s), locks, 50);
  assert.equal(await a.claim(), 'owner');
  assert.equal(await b.claim(), 'elsewhere', 'not granted within the wait');
  assert.equal(await b.takeOver(), 'owner');
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(seen.a, ['owner', 'taken']);
  assert.deepEqual(seen.b, ['elsewhere', 'owner']);
});

test('a page without Web Locks writes its autosave', async () => {
  const owner = new AutosaveOwner(() => {}, null);
  assert.equal(await owner.claim(), 'owner');
});
