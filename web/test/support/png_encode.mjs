// Writes small RGBA8 PNGs (for brush tips in tests) without dependencies.
import { deflateSync } from 'node:zlib';

const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

export function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 255] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'latin1');
  data.copy(out, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
  return out;
}

/// A PNG of `width` x `height` whose pixel (x, y) is `pixel(x, y)` = [r, g, b, a] (0..255).
export function encodePng(width, height, pixel) {
  const raw = Buffer.alloc(height * (1 + 4 * width));
  for (let y = 0; y < height; y++) {
    const row = y * (1 + 4 * width);  // filter byte 0 (none), then the row's RGBA
    for (let x = 0; x < width; x++) raw.set(pixel(x, y), row + 1 + 4 * x);
  }
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 6, 0, 0, 0], 8);  // 8 bits, RGBA, deflate, no filter method, not interlaced
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  return new Uint8Array(Buffer.concat([signature, chunk('IHDR', header),
    chunk('IDAT', deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]));
}

/// A soft round tip: opaque black in the middle fading to transparent at the edge.
export function softDotPng(size = 32) {
  const r = size / 2;
  return encodePng(size, size, (x, y) => {
    const d = Math.hypot(x + 0.5 - r, y + 0.5 - r) / r;
    return [0, 0, 0, Math.round(255 * Math.max(0, 1 - d))];
  });
}

/// A textured tip: a square of stripes (alpha alternating every two columns).
export function stripesPng(size = 24) {
  return encodePng(size, size, (x) => [0, 0, 0, (x >> 1) % 2 ? 255 : 40]);
}

/// `png` with its (single) IDAT chunk's data changed by `edit(data)` in place and the chunk's CRC
/// computed again, so a decoder gets past the chunk checks to the image data itself.
export function editImageData(png, edit) {
  const out = Buffer.from(png);
  for (let pos = 8; pos + 12 <= out.length;) {
    const length = out.readUInt32BE(pos);
    if (out.toString('latin1', pos + 4, pos + 8) === 'IDAT') {
      edit(out.subarray(pos + 8, pos + 8 + length));
      out.writeUInt32BE(crc32(out.subarray(pos + 4, pos + 8 + length)), pos + 8 + length);
      return new Uint8Array(out);
    }
    pos += 12 + length;
  }
  throw new Error('no IDAT chunk');
}
