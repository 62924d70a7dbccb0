import test from 'node:test';
import assert from 'node:assert/strict';

import { APP_METHODS, MODULE_NAMES } from '../src/core_names.js';
import { loadModule } from './support/load_core.mjs';

// Methods every embind class handle has; not ours.
const EMBIND_HANDLE = new Set(['constructor', 'isAliasOf', 'clone', 'delete', 'isDeleted', 'deleteLater']);

test('the App class exports exactly the documented methods', async () => {
  const m = await loadModule();
  const names = Object.getOwnPropertyNames(m.App.prototype).filter((n) => !EMBIND_HANDLE.has(n));
  assert.deepEqual([...names].sort(), [...APP_METHODS].sort());
});

test('the module exposes the App class, malloc/free and the heaps', async () => {
  const m = await loadModule();
  for (const n of MODULE_NAMES) assert.ok(m[n] !== undefined, `${n} is exported`);
  assert.equal(typeof m.App, 'function');
});
