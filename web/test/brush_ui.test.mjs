// The brush panel's calls through the wasm module: tips are added, refused, renamed, removed and
// undone as the tip picker does it, and the panel's brush settings reach the strokes drawn next.
import test from 'node:test';
import assert from 'node:assert/strict';

import { applyBrush, DEFAULT_BRUSH, mergeBrush } from '../src/brush.js';
import { Phase, RecordQueue } from '../src/records.js';
import { loadCore } from './support/load_core.mjs';
import { ok, refused } from './support/results.mjs';
import { editImageData, encodePng, softDotPng, stripesPng } from './support/png_encode.mjs';

function drawLine(core, x0, y0, x1, y1, n = 30) {
  const q = new RecordQueue();
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, 0.3 + 0.5 * t, 0, 0, i * 8);
  }
  q.push(Phase.Up, 1, 0, x1, y1, 0.8, 0, 0, n * 8 + 8);
  const { data, count } = q.take();
  ok(core.pointer(data, count), 'the line');
  core.frame();
}

const strokes = (core) => JSON.parse(core.saveProject()).strokes;
/// Chooses the tip as the tip picker does: the brush's other settings stay.
function paintWith(core, tipId) {
  const { kind, softness, spacing, flowRate, jitter, tiltTurns, tiltStretch } = core.getBrushStyle();
  return core.setBrushStyle({ kind, softness, spacing, flowRate, jitter, tipId, tiltTurns, tiltStretch });
}

test('a loaded PNG becomes a listed tip with its size, its bytes kept verbatim; undo and redo take it back and again', async () => {
  const core = await loadCore();
  const png = softDotPng(32);
  const id = ok(core.addBrushTip('soft dot', png));
  assert.match(id, /^t\d+$/);
  assert.deepEqual(core.brushTips(), [{ id, name: 'soft dot', width: 32, height: 32 }]);
  assert.deepEqual([...ok(core.brushTipPng(id))], [...png]);
  assert.ok(core.canUndo());
  ok(core.undo());
  assert.deepEqual(core.brushTips(), []);
  refused(core.brushTipPng(id), new RegExp(`^no brush tip ${id}$`));
  ok(core.redo());
  assert.deepEqual(core.brushTips().map((t) => t.id), [id]);
  core.dispose();
});

// Each refusal names what is wrong with the file (the core's message, matched here).
const broken = {
  'a JPEG': [new Uint8Array([0xff, 0xd8, 0xff, 0xe0, 0, 16, 0x4a, 0x46, 0x49, 0x46, 0, 1]), /^not a PNG file$/],
  'text': [new TextEncoder().encode('not an image at all'), /^not a PNG file$/],
  'an empty file': [new Uint8Array(0), /^not a PNG file$/],
  'a PNG cut inside its signature': [softDotPng(32).slice(0, 5), /^truncated PNG: it ends inside the signature$/],
  'a truncated PNG': [softDotPng(32).slice(0, 60), /^truncated PNG: a chunk runs past the end of the file$/],
  'a PNG with a damaged chunk (bad CRC)': [(() => {
    const p = softDotPng(32);
    p[p.length - 20] ^= 0x5a;  // inside IDAT, its CRC left as it was
    return p;
  })(), /^corrupt PNG: bad CRC in chunk IDAT$/],
  // The chunk's CRC is computed again, so the damage reaches the decompressor.
  'a PNG with a damaged pixel stream': [editImageData(softDotPng(32), (d) => {
    for (let i = 2; i < d.length - 4; i++) d[i] ^= 0x5a;  // keep the zlib header and checksum
  }), /^corrupt PNG: (corrupt )?image data: \S/],
  'a PNG whose pixel stream fails its checksum': [editImageData(softDotPng(32), (d) => { d[d.length - 1] ^= 1; }),
    /^corrupt PNG: (corrupt )?image data: checksum mismatch$/],
  'a PNG wider than 512 px': [encodePng(513, 1, () => [0, 0, 0, 255]),
    /^a brush tip can be at most 512 x 512 px \(this image is 513 x 1\)$/],
  'a file over 2 MiB': [new Uint8Array(3 << 20), /^a brush tip file can be at most 2 MiB \(this one is 3 MiB\)$/],
};

for (const [what, [bytes, reason]] of Object.entries(broken)) {
  test(`${what} is refused as a tip with its reason, and nothing changes`, async () => {
    const core = await loadCore();
    drawLine(core, 10, 10, 200, 80);
    const before = core.saveProject();
    const revision = core.documentRevision();
    refused(core.addBrushTip('bad', bytes), reason);
    assert.equal(core.saveProject(), before);
    assert.equal(core.documentRevision(), revision);
    assert.deepEqual(core.brushTips(), []);
    core.dispose();
  });
}

test('a tip is renamed and removed as undoable edits; removing the chosen tip puts the brush back on the round tip', async () => {
  const core = await loadCore();
  const a = ok(core.addBrushTip('dot', softDotPng(16)));
  const b = ok(core.addBrushTip('stripes', stripesPng(24)));
  assert.notEqual(a, b);
  ok(core.renameBrushTip(b, 'canvas'));
  assert.deepEqual(core.brushTips().map((t) => t.name), ['dot', 'canvas']);
  ok(core.undo());
  assert.deepEqual(core.brushTips().map((t) => t.name), ['dot', 'stripes']);

  ok(paintWith(core, b));
  assert.equal(core.getBrushStyle().tipId, b);
  ok(core.removeBrushTip(b));
  assert.deepEqual(core.brushTips().map((t) => t.id), [a]);
  assert.equal(core.getBrushStyle().tipId, '', 'the brush is back on the round tip');
  ok(core.undo());
  assert.deepEqual(core.brushTips().map((t) => t.id), [a, b]);

  assert.equal(refused(core.removeBrushTip('t999999')), 'no brush tip t999999');
  assert.equal(refused(core.renameBrushTip('t999999', 'x')), 'no brush tip t999999');
  core.dispose();
});

test('the panel\'s brush settings reach the next stroke; strokes drawn before keep theirs', async () => {
  const core = await loadCore();
  let brush = mergeBrush(DEFAULT_BRUSH, { maxWidth: 20, minWidth: 4 });
  assert.equal(applyBrush(core, brush), '', 'the core takes the panel\'s settings');
  drawLine(core, 20, 20, 300, 40);
  const tip = ok(core.addBrushTip('dot', softDotPng(32)));
  ok(paintWith(core, tip));
  brush = mergeBrush(brush, { kind: 'paint', opacity: 0.6, softness: 0.5, spacing: 0.4, jitter: 0.3 });
  assert.equal(applyBrush(core, brush), '', 'the core takes the panel\'s settings');
  drawLine(core, 20, 120, 300, 140);
  brush = mergeBrush(brush, { kind: 'air', flowRate: 35 });
  assert.equal(applyBrush(core, brush), '', 'the core takes the panel\'s settings');
  drawLine(core, 20, 220, 300, 240);

  const [solid, paint, air] = strokes(core);
  assert.equal(solid.style.brush, undefined, 'a solid stroke saves no brush settings');
  assert.equal(paint.style.color[3], 0.6);
  const { kind, softness, spacing, jitter, tip: paintedWith } = paint.style.brush;
  assert.deepEqual({ kind, softness, spacing, jitter, tip: paintedWith }, { kind: 'paint', softness: 0.5, spacing: 0.4, jitter: 0.3, tip });
  assert.equal(air.style.brush.kind, 'air');
  assert.equal(air.style.brush.flowRate, 35);
  assert.notEqual(paint.style.brush.seed, air.style.brush.seed, 'each stroke gets its own jitter seed');
  core.dispose();
});
