import test from 'node:test';
import assert from 'node:assert/strict';

import { MODULE_NAMES, STUDIO_METHODS } from '../src/core_names.js';
import { loadModule } from './support/load_core.mjs';

// Methods every embind class handle has; not ours.
const EMBIND_HANDLE = new Set(['constructor', 'isAliasOf', 'clone', 'delete', 'isDeleted', 'deleteLater']);

test('the Studio class exports exactly the documented methods', async () => {
  const m = await loadModule();
  const names = Object.getOwnPropertyNames(m.Studio.prototype).filter((n) => !EMBIND_HANDLE.has(n));
  assert.equal(new Set(STUDIO_METHODS).size, STUDIO_METHODS.length, 'STUDIO_METHODS lists each name once');
  assert.deepEqual([...names].sort(), [...STUDIO_METHODS].sort());
});

test('the module exposes the Studio class, malloc/free and the heaps', async () => {
  const m = await loadModule();
  for (const n of MODULE_NAMES) assert.ok(m[n] !== undefined, `${n} is exported`);
  assert.equal(typeof m.Studio, 'function');
  assert.equal(m.App, undefined, 'the old App class is gone');
});
