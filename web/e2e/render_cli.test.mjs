// scripts/render, the render-farm unit: frame ranges rendered by separate processes join into
// the same PNGs, byte for byte, as one run; a bad project or bad arguments exit non-zero with a
// clear message and leave no file behind.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { gifInfo } from './support/gif_info.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const house = join(root, 'public/examples/house.inkbetween.json');
const render = (...args) => spawnSync(process.execPath, [join(root, 'scripts/render.mjs'), ...args], { encoding: 'utf8', timeout: 240_000 });
const scratch = () => mkdtempSync(join(tmpdir(), 'inkbetween-render-test-'));

test('ranges rendered apart join into the PNGs of one run, byte for byte', { timeout: 600_000 }, () => {
  const apart = scratch(), whole = scratch();
  try {
    for (const frames of ['0-3', '4-7']) {
      const r = render(house, '--out', apart, '--format', 'png', '--frames', frames, '--size', '320x180');
      assert.equal(r.status, 0, r.stderr);
    }
    const r = render(house, '--out', whole, '--format', 'png', '--frames', '0-7', '--size', '320x180');
    assert.equal(r.status, 0, r.stderr);
    const names = readdirSync(whole).sort();
    assert.deepEqual(names, [0, 1, 2, 3, 4, 5, 6, 7].map((f) => `house_000${f}.png`));
    assert.deepEqual(readdirSync(apart).sort(), names, 'no .partial file is left');
    for (const n of names) assert.ok(readFileSync(join(apart, n)).equals(readFileSync(join(whole, n))), `${n} is the same file`);
    // Frames differ from one another (the camera orbits): the comparison compares something.
    assert.ok(!readFileSync(join(whole, names[0])).equals(readFileSync(join(whole, names[7]))));
  } finally {
    rmSync(apart, { recursive: true, force: true });
    rmSync(whole, { recursive: true, force: true });
  }
});

test('a GIF of a range is one file named by the range', { timeout: 300_000 }, () => {
  const out = scratch();
  try {
    const r = render(house, '--out', out, '--format', 'gif', '--frames', '10-13', '--size', '256x144');
    assert.equal(r.status, 0, r.stderr);
    assert.deepEqual(readdirSync(out), ['house_0010-0013.gif']);
    const info = gifInfo(new Uint8Array(readFileSync(join(out, 'house_0010-0013.gif'))));
    assert.deepEqual([info.width, info.height, info.frames.length], [256, 144, 4]);
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});

test('a bad project or bad arguments exit non-zero with a clear message and write nothing', { timeout: 300_000 }, () => {
  const out = scratch();
  try {
    const bad = join(out, 'bad.inkbetween.json');
    writeFileSync(bad, '{"format":"inkbetween","version":5,"strokes":[{"id":3}]}');
    const dest = join(out, 'frames');
    let r = render(bad, '--out', dest, '--format', 'png');
    assert.equal(r.status, 2);
    assert.match(r.stderr, /cannot be opened: strokes\[0\]\.id: expected a string, got a number/);
    r = render(join(out, 'missing.json'), '--out', dest);
    assert.equal(r.status, 2);
    assert.match(r.stderr, /cannot read/);
    r = render(house, '--out', dest, '--format', 'tiff');
    assert.equal(r.status, 1);
    assert.match(r.stderr, /--format is png, webm or gif/);
    r = render(house, '--out', dest, '--frames', '0-500', '--size', '64x64');
    assert.equal(r.status, 2);
    assert.match(r.stderr, /past the last frame \(71\)/);
    r = render(house, '--out', dest, '--size', '9000x10');
    assert.equal(r.status, 1);
    assert.match(r.stderr, /16 to 8192/);
    assert.deepEqual(readdirSync(out).sort(), ['bad.inkbetween.json'], 'no output directory or file was made');
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});
