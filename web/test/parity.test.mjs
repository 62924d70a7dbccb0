// The wasm build fits the recorded corpus exactly as the native build does: ink_fit_dump
// (native_tests/parity/fit_dump.cpp) prints the pointer records it fed an Editor and the paths
// that came out; the same records go through the wasm Studio here.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';

import { RECORD_SIZE } from '../src/records.js';
import { loadCore, root } from './support/load_core.mjs';
import { ok } from './support/results.mjs';

const nativeBuild = resolve(root, process.env.INK_NATIVE_BUILD ?? 'build/native');
const dumpTool = resolve(nativeBuild, 'ink_fit_dump');

function assertClose(actual, expected, what) {
  assert.equal(actual.length, expected.length, `${what}: length`);
  for (let i = 0; i < expected.length; i++) {
    const tol = 1e-6 * Math.max(1, Math.abs(expected[i]));
    assert.ok(Math.abs(actual[i] - expected[i]) <= tol,
      `${what}[${i}]: wasm ${actual[i]} vs native ${expected[i]}`);
  }
}

test('wasm fits of the recorded strokes match the native fits', async () => {
  assert.ok(existsSync(dumpTool), `${dumpTool} is built (INK_NATIVE_BUILD names the native build dir)`);
  const golden = JSON.parse(execFileSync(dumpTool, { maxBuffer: 64 << 20 }).toString());
  assert.ok(golden.strokes.length >= 6);
  const core = await loadCore();
  let segments = 0;
  for (const g of golden.strokes) {
    core.newProject();
    const records = Float64Array.from(g.records);
    const count = records.length / RECORD_SIZE;
    for (let i = 0; i < count; i += g.recordsPerFrame) {
      const n = Math.min(g.recordsPerFrame, count - i);
      ok(core.pointer(records.subarray(i * RECORD_SIZE), n), `${g.name}: records ${i}..${i + n}`);
      core.frame();
    }
    assert.equal(core.stats().strokes, g.strokes, `${g.name}: stroke count`);
    if (!g.points) continue;
    const p = core.strokePath(g.strokes - 1);
    assertClose(p.points, g.points, `${g.name} points`);
    assertClose(p.widths, g.widths, `${g.name} widths`);
    assertClose(p.alphas, g.alphas, `${g.name} alphas`);
    segments += (p.points.length / 2 - 1) / 3;
  }
  assert.ok(segments > 100, `compared ${segments} segments`);
  core.dispose();
});
