// What a GIF holds, read block by block (GIF89a): its logical size, and per frame its delay
// (ms), size and whether it carries a palette of its own. Enough to check an export, no decoder.
export function gifInfo(bytes) {
  const b = bytes;
  const text = String.fromCharCode(...b.subarray(0, 6));
  if (text !== 'GIF89a' && text !== 'GIF87a') throw new Error(`not a GIF (${text})`);
  const width = b[6] | (b[7] << 8), height = b[8] | (b[9] << 8);
  const packed = b[10];
  let at = 13 + ((packed & 0x80) ? 3 * (2 << (packed & 7)) : 0);
  const frames = [];
  let delay = 0, transparent = false;
  const skipSubBlocks = () => { while (b[at] !== 0) at += b[at] + 1; at += 1; };
  for (;;) {
    const kind = b[at++];
    if (kind === 0x3b) break;  // trailer
    if (kind === 0x21) {
      const label = b[at++];
      if (label === 0xf9) {
        transparent = Boolean(b[at + 1] & 1);
        delay = (b[at + 2] | (b[at + 3] << 8)) * 10;
      }
      skipSubBlocks();
    } else if (kind === 0x2c) {
      const w = b[at + 4] | (b[at + 5] << 8), h = b[at + 6] | (b[at + 7] << 8);
      const local = b[at + 8];
      at += 9;
      if (local & 0x80) at += 3 * (2 << (local & 7));
      at += 1;  // LZW minimum code size
      skipSubBlocks();
      frames.push({ delay, transparent, width: w, height: h, ownPalette: Boolean(local & 0x80) });
    } else {
      throw new Error(`unexpected GIF block 0x${kind?.toString(16)} at ${at - 1}`);
    }
  }
  return { width, height, globalPalette: Boolean(packed & 0x80), frames };
}
