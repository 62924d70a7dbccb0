// Budget: the app's .wasm + .js together stay within 400 KB gzip-compressed (issue 2).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';

const build = fileURLToPath(new URL('../../public/build/', import.meta.url));

test('wasm + js of the app are at most 400 KB gzipped', () => {
  const bytes = ['inkbetween.wasm', 'inkbetween.js']
    .map((name) => gzipSync(readFileSync(build + name), { level: 9 }).length)
    .reduce((a, b) => a + b, 0);
  console.log(`app module: ${(bytes / 1024).toFixed(1)} KB gzipped`);
  assert.ok(bytes <= 400 * 1024, `${bytes} bytes gzipped`);
});
