import test from 'node:test';
import assert from 'node:assert/strict';
import { deflateSync } from 'node:zlib';

import { decodePng } from './support/png.mjs';

function chunk(type, data) {
  const len = Buffer.alloc(4); len.writeUInt32BE(data.length);
  return Buffer.concat([len, Buffer.from(type, 'latin1'), data, Buffer.alloc(4)]);  // CRC unchecked
}

test('the PNG decoder undoes every row filter', () => {
  const w = 3, h = 5;
  const pixels = [];
  for (let i = 0; i < w * h; i++) pixels.push([i * 13 % 256, i * 29 % 256, i * 71 % 256]);
  const rows = [];
  for (let y = 0; y < h; y++) {
    const filter = y;  // 0 none, 1 sub, 2 up, 3 average, 4 paeth
    const line = pixels.slice(y * w, (y + 1) * w).flat();
    const prev = y ? pixels.slice((y - 1) * w, y * w).flat() : new Array(w * 3).fill(0);
    const enc = line.map((v, i) => {
      const a = i >= 3 ? line[i - 3] : 0, b = prev[i], c = i >= 3 ? prev[i - 3] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      return (v - pred) & 255;
    });
    rows.push(filter, ...enc);
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4); ihdr[8] = 8; ihdr[9] = 2;
  const png = Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr), chunk('IDAT', deflateSync(Buffer.from(rows))), chunk('IEND', Buffer.alloc(0))]);
  const img = decodePng(png);
  assert.equal(img.width, w);
  assert.equal(img.height, h);
  for (let i = 0; i < w * h; i++) {
    assert.deepEqual([...img.data.subarray(i * 4, i * 4 + 4)], [...pixels[i], 255], `pixel ${i}`);
  }
});
