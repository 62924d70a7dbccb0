// Getting the animation out, in the real browser: camera view framed on the output at any
// window size, an exported frame equal to the player's picture, every picture format from every shipped
// example decoded again and compared with the player's frames, cancelling, bad requests, and
// the encoders loaded only when exporting.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { unzipSync } from 'fflate';

import { decodePng } from '../test/support/png.mjs';
import { gifInfo } from './support/gif_info.mjs';
import { differingPixels, startStudio } from './support/studio_page.mjs';

let run, studio, page;
before(async () => { run = await startStudio({ width: 1100, height: 900 }); studio = run.studio; page = studio.page; });
after(async () => { await run?.close(); });

const EXAMPLES = ['bouncing-ball', 'house', 'head', 'butterfly', 'hand', 'runner', 'airplane'];
const bytesOf = (r) => new Uint8Array(Buffer.from(r.base64, 'base64'));
const exportFile = (options) => studio.call((ib, o) => ib.exportFile(o), options);
const open = async (i) => {
  const r = await studio.call((ib, n) => ib.openExample(n), i);
  assert.ok(r.ok, r.error);
  await studio.settle();
};

// The field's centre on the canvas and whether the whole field is on it, from the view.
function framing(v, output) {
  const fieldW = 720 * output.width / output.height;
  return {
    centreX: v.panX + 640 * v.zoom, centreY: v.panY + 360 * v.zoom,
    fits: fieldW * v.zoom <= v.widthCss + 0.01 && 720 * v.zoom <= v.heightCss + 0.01,
  };
}

test('camera view shows the output framed the same way at any window size; F fits it again', async () => {
  await open(1);
  const output = await studio.call((ib) => ib.output());
  assert.deepEqual(output, { width: 1280, height: 720, background: 'paper', safeArea: true });
  for (const size of [{ width: 1100, height: 900 }, { width: 760, height: 820 }, { width: 1400, height: 700 }]) {
    await page.setViewportSize(size);
    await studio.settle();
    const v = await studio.call((ib) => ib.getView());
    const f = framing(v, output);
    assert.ok(Math.abs(f.centreX - v.widthCss / 2) < 0.5 && Math.abs(f.centreY - v.heightCss / 2) < 0.5,
      `field centred at ${size.width}x${size.height}: ${JSON.stringify(f)} on ${v.widthCss}x${v.heightCss}`);
    assert.ok(f.fits, `the whole field is on the canvas at ${size.width}x${size.height}`);
  }
  await page.setViewportSize({ width: 1100, height: 900 });
  await studio.settle();
  await studio.open();  // the canvas box moved with the layout
  const fitted = await studio.call((ib) => ib.getView());
  await studio.call((ib) => ib.setView({ panX: 5, panY: -40, zoom: 0.3 }));
  await page.keyboard.press('f');
  await studio.settle();
  const back = await studio.call((ib) => ib.getView());
  assert.ok(Math.abs(back.zoom - fitted.zoom) < 1e-9 && Math.abs(back.panX - fitted.panX) < 1e-6, 'F frames the output again');
  // Outside the field the paper is dimmed; inside it stays paper.
  const img = await studio.pixels();
  const at = (x, y) => img.data[4 * (y * img.width + x)];
  const f = framing(back, output);
  assert.ok(at(4, 4) < 200, `outside the field is dimmed (${at(4, 4)})`);
  assert.ok(at(Math.round(f.centreX - 600 * back.zoom), Math.round(f.centreY - 340 * back.zoom)) > 245, 'inside the field is paper');
});

test('an exported frame is exactly the picture the player shows at the same size', async () => {
  await open(1);
  const v = await studio.call((ib) => ib.getView());
  const W = Math.round(v.widthCss), H = Math.round(v.heightCss);
  assert.ok((await studio.call((ib, o) => ib.setOutput(o), { width: W, height: H, safeArea: false })).ok);
  // The output's own view: the field filling W x H.
  const zoom = H / 720;
  // The player flattens curves for zoom steps of 1.5x (core/render/frame_builder.cpp), the export
  // for its own scale: zoomed far away first, the player flattens anew at the output's zoom.
  await studio.call((ib) => { ib.setView({ zoom: 8 }); ib.renderNow(); });
  await studio.call((ib, x) => { ib.goToFrame(20); ib.setView(x); }, { panX: -(640 - 360 * W / H) * zoom, panY: 0, zoom });
  const player = await studio.pixels();
  const r = await exportFile({ format: 'png', frames: '20' });
  assert.ok(r.ok, r.error);
  assert.equal(r.name, 'house_0020.png');
  const exported = decodePng(Buffer.from(r.base64, 'base64'));
  assert.equal(exported.width, W);
  assert.equal(exported.height, H);
  // The frame's 1.5 px outline runs along the canvas's edge in the player: leave 3 px out.
  const crop = (img) => {
    const w = img.width - 6, h = img.height - 6, data = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; ++y) data.set(img.data.subarray(4 * ((y + 3) * img.width + 3), 4 * ((y + 3) * img.width + 3 + w)), 4 * y * w);
    return { width: w, height: h, data };
  };
  const inked = differingPixels(crop(exported), { ...crop(exported), data: new Uint8Array(crop(exported).data.length).fill(255) }, 40);
  assert.ok(inked > 20000, `the frame has the house in it (${inked} inked px)`);
  assert.equal(differingPixels(crop(player), crop(exported), 1), 0, 'player and export agree pixel for pixel');
  await studio.call((ib) => ib.undo());
  assert.deepEqual(await studio.call((ib) => ib.output()), { width: 1280, height: 720, background: 'paper', safeArea: true }, 'the output is one undo step');
});

// Decodes `video` (base64) in the page with mediabunny: frame count, size and the first frame's
// mean difference from the PNG of the same frame (0..255).
const decodeVideo = (video, png) => studio.call(async (ib, x) => {
  const mb = await import('/vendor/mediabunny.js');
  const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const input = new mb.Input({ source: new mb.BufferSource(bytes(x.video).buffer), formats: mb.ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  const stats = await track.computePacketStats();
  const sink = new mb.CanvasSink(track, { width: track.displayWidth, height: track.displayHeight, fit: 'fill' });
  const first = await sink.getCanvas(0);
  const a = first.canvas.getContext('2d').getImageData(0, 0, track.displayWidth, track.displayHeight).data;
  const bitmap = await createImageBitmap(new Blob([bytes(x.png)], { type: 'image/png' }));
  const c = new OffscreenCanvas(bitmap.width, bitmap.height);
  c.getContext('2d').drawImage(bitmap, 0, 0);
  const b = c.getContext('2d').getImageData(0, 0, bitmap.width, bitmap.height).data;
  let sum = 0;
  for (let i = 0; i < a.length; i += 4) sum += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
  return { frames: stats.packetCount, width: track.displayWidth, height: track.displayHeight, meanDiff: sum / (a.length / 4 * 3) };
}, { video, png });

// Rasterises an SVG (text) or plays a Lottie (JSON text) at `frame` in the page and counts the
// pixels that differ from the PNG (base64) by more than 64 in a channel.
const vectorAgainstPng = (kind, content, png, frame) => studio.call(async (ib, x) => {
  const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const bitmap = await createImageBitmap(new Blob([bytes(x.png)], { type: 'image/png' }));
  const W = bitmap.width, H = bitmap.height;
  const ref = new OffscreenCanvas(W, H);
  ref.getContext('2d').drawImage(bitmap, 0, 0);
  const b = ref.getContext('2d').getImageData(0, 0, W, H).data;
  const c = document.createElement('canvas');
  c.width = W; c.height = H;
  const ctx = c.getContext('2d');
  if (x.kind === 'svg') {
    const img = new Image();
    img.src = URL.createObjectURL(new Blob([x.content], { type: 'image/svg+xml' }));
    await img.decode();
    ctx.drawImage(img, 0, 0, W, H);
  } else {
    const holder = document.createElement('div');
    holder.style.cssText = `position:fixed;left:0;top:0;width:${W}px;height:${H}px;visibility:hidden`;
    document.body.append(holder);
    // lottie-web's SVG renderer draws the frame; its <svg> is then rasterised like ours.
    const anim = window.lottie.loadAnimation({ container: holder, renderer: 'svg', loop: false, autoplay: false,
      animationData: JSON.parse(x.content) });
    await new Promise((ok) => (anim.isLoaded ? ok() : anim.addEventListener('DOMLoaded', ok)));
    anim.goToAndStop(x.frame, true);
    const svg = holder.querySelector('svg');
    svg.setAttribute('width', String(W));
    svg.setAttribute('height', String(H));
    const img = new Image();
    img.src = URL.createObjectURL(new Blob([new XMLSerializer().serializeToString(svg)], { type: 'image/svg+xml' }));
    await img.decode();
    ctx.drawImage(img, 0, 0, W, H);
    anim.destroy();
    holder.remove();
  }
  const a = ctx.getImageData(0, 0, W, H).data;
  let off = 0, inked = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (b[i] < 200 || b[i + 1] < 200 || b[i + 2] < 200) ++inked;
    if (Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2])) > 64) ++off;
  }
  return { off, inked, total: a.length / 4 };
}, { kind, content, png, frame });

// The encoders (GIF's two palettes, WebM, MP4) take the same frames the PNGs are; they run on
// two examples (a scene that moves, and the butterfly's coloured fills), every picture
// format on every example: the suite's time is near its limit and each example costs ~8 s more
// in the encoders and their decoding.
const ENCODED = new Set(['bouncing-ball', 'butterfly']);

test('every picture format from every shipped example, and every encoder on two, decodes again to the player\'s frames', { timeout: 600_000 }, async () => {
  await page.addScriptTag({ path: 'node_modules/lottie-web/build/player/lottie.min.js' });
  for (const [i, stem] of EXAMPLES.entries()) {
    await open(i);
    const pngs = [];
    for (let f = 0; f <= 3; ++f) pngs.push(await exportFile({ format: 'png', frames: String(f) }));
    for (const p of pngs) assert.ok(p.ok, `${stem}: ${p.error}`);
    const frame0 = decodePng(Buffer.from(pngs[0].base64, 'base64'));
    assert.deepEqual([frame0.width, frame0.height], [1280, 720], `${stem}: PNG at the output size`);
    // The bouncing ball was a still of its key poses on the sketch layer; it is a scene now whose
    // ball falls from its first frame: frames 0 and 3 differ.
    if (stem === 'bouncing-ball') assert.ok(!Buffer.from(bytesOf(pngs[0])).equals(Buffer.from(bytesOf(pngs[3]))), `${stem}: it plays`);

    const zip = await exportFile({ format: 'png-zip', frames: '0-3' });
    assert.ok(zip.ok, zip.error);
    const entries = unzipSync(bytesOf(zip));
    assert.deepEqual(Object.keys(entries).sort(), [0, 1, 2, 3].map((f) => `${stem}_000${f}.png`), `${stem}: one PNG per frame`);
    for (let f = 0; f <= 3; ++f)
      assert.ok(Buffer.from(entries[`${stem}_000${f}.png`]).equals(Buffer.from(bytesOf(pngs[f]))), `${stem}: zip frame ${f} is the PNG of frame ${f}`);

    for (const palette of ENCODED.has(stem) ? ['global', 'frame'] : []) {
      const gif = await exportFile({ format: 'gif', frames: '0-3', palette });
      assert.ok(gif.ok, gif.error);
      const info = gifInfo(bytesOf(gif));
      assert.deepEqual([info.width, info.height], [1280, 720]);
      assert.equal(info.frames.length, 4, `${stem}: 4 GIF frames`);
      for (const fr of info.frames) assert.equal(fr.delay, 40, 'a 24 fps frame lasts 1/24 s, in GIF centiseconds 4');
      assert.equal(info.frames.slice(1).some((fr) => fr.ownPalette), palette === 'frame', `${stem}: ${palette} palette`);
    }

    for (const format of ENCODED.has(stem) ? ['webm', 'mp4'] : []) {
      const video = await exportFile({ format, frames: '0-3' });
      if (!video.ok) {
        // A browser without the encoder says so; Chromium here has both.
        assert.match(video.error, /cannot encode|no video encoder/);
        continue;
      }
      const d = await decodeVideo(video.base64, pngs[0].base64);
      assert.equal(d.frames, 4, `${stem}: ${format} holds 4 frames`);
      assert.deepEqual([d.width, d.height], [1280, 720]);
      assert.ok(d.meanDiff < 4, `${stem}: ${format}'s first frame is the PNG's, up to the encoder (mean ${d.meanDiff.toFixed(2)})`);
    }

    const svg = await exportFile({ format: 'svg', frames: '2' });
    assert.ok(svg.ok, svg.error);
    const svgText = Buffer.from(svg.base64, 'base64').toString();
    assert.match(svgText, /^<\?xml [^>]*>\n<svg [^>]*width="1280" height="720"/);
    const s = await vectorAgainstPng('svg', svgText, pngs[2].base64, 2);
    assert.ok(s.inked > 1000 && s.off <= 0.01 * s.total, `${stem}: the SVG rasterises to the PNG (${JSON.stringify(s)})`);
    const svgZip = await exportFile({ format: 'svg-zip', frames: '0-3' });
    assert.equal(Object.keys(unzipSync(bytesOf(svgZip))).length, 4);

    const lottie = await exportFile({ format: 'lottie' });
    assert.ok(lottie.ok, lottie.error);
    const json = Buffer.from(lottie.base64, 'base64').toString();
    const timeline = await studio.call((ib) => ib.timeline());
    const doc = JSON.parse(json);
    assert.deepEqual([doc.w, doc.h, doc.fr, doc.op], [1280, 720, timeline.fps, timeline.frameCount]);
    // Every frame is in some layer; lottie-web then plays frame 2 from the layers that hold it
    // (the picture is theirs alone): the butterfly's whole file, 24 MB of soft dabs, takes
    // lottie-web a minute to build for 48 frames.
    for (let f = 0; f < doc.op; ++f) assert.ok(doc.layers.some((y) => y.ip <= f && f < y.op), `${stem}: frame ${f} has a layer`);
    const atFrame2 = { ...doc, layers: doc.layers.filter((y) => y.ip <= 2 && 2 < y.op) };
    const l = await vectorAgainstPng('lottie', JSON.stringify(atFrame2), pngs[2].base64, 2);
    assert.ok(l.inked > 1000 && l.off <= 0.01 * l.total, `${stem}: lottie-web plays frame 2 as the PNG (${JSON.stringify(l)})`);
  }
});

test('a transparent background exports with alpha; the output survives save and reload', async () => {
  await open(1);
  assert.ok((await studio.call((ib) => ib.setOutput({ width: 640, height: 640, background: 'transparent' }))).ok);
  const r = await exportFile({ format: 'png', frames: '0' });
  const img = decodePng(Buffer.from(r.base64, 'base64'));
  assert.deepEqual([img.width, img.height], [640, 640]);
  assert.equal(img.data[3], 0, 'the corner is transparent');
  let opaque = 0;
  for (let i = 3; i < img.data.length; i += 4) if (img.data[i] === 255) ++opaque;
  assert.ok(opaque > 5000, `the house is opaque (${opaque} px)`);
  const gif = await exportFile({ format: 'gif', frames: '0-1' });
  assert.ok(gif.ok, gif.error);
  assert.ok(gifInfo(bytesOf(gif)).frames.every((f) => f.transparent), 'the GIF has a transparent colour');
  for (const f of gifInfo(bytesOf(await exportFile({ format: 'gif', frames: '0-1' }))).frames) assert.equal(f.width, 640);
  assert.match(await studio.call((ib) => ib.projectText()), /"output":\{"width":640,"height":640,"background":"transparent","safeArea":true\}/);
  await studio.call((ib) => ib.autosaveNow());
  await studio.reload();
  assert.deepEqual(await studio.call((ib) => ib.output()), { width: 640, height: 640, background: 'transparent', safeArea: true });
});

test('a project with neither a drawing nor a scene has nothing to export, and says so', async () => {
  await studio.call((ib) => ib.newProject());
  const r = await exportFile({ format: 'png', frames: '0' });
  assert.equal(r.ok, false);
  assert.match(r.error, /nothing to export: draw something, or place a model in the scene/);
});

test('the dialog sets the output and exports; Cancel stops an export and changes nothing', async () => {
  await open(2);
  const before = await studio.call((ib) => ib.projectText());
  await page.getByTestId('file-menu-button').click();
  await page.getByTestId('file-export').click();
  await page.getByTestId('output-preset').selectOption('1080x1080');
  assert.deepEqual(await studio.call((ib) => ib.output()), { width: 1080, height: 1080, background: 'paper', safeArea: true });
  await page.getByTestId('export-format').selectOption('png-zip');
  await page.getByTestId('export-frames').fill('0-60');
  const download = page.waitForEvent('download', { timeout: 5000 }).then(() => true, () => false);
  await page.getByTestId('export-start').click();
  await studio.textMatching('export-status', /frame [1-9]\d* of 61/);
  await page.getByTestId('export-cancel').click();
  assert.match(await studio.textMatching('export-status', /cancelled/), /Export cancelled; nothing was written/);
  assert.equal(await download, false, 'nothing was downloaded');
  await studio.call((ib) => ib.undo());  // the preset change
  assert.equal(await studio.call((ib) => ib.projectText()), before, 'the project is as it was');
  await page.getByTestId('export-frames').fill('0-500');
  await page.getByTestId('export-start').click();
  assert.match(await studio.textMatching('export-status', /past/), /Frame 500 is past the last frame \(71\)/);
  await page.getByTestId('output-width').fill('9000');
  await page.getByTestId('output-width').dispatchEvent('change');
  assert.match(await studio.textMatching('export-status', /8192/), /16 to 8192/);
  await page.getByTestId('export-close').click();
  assert.deepEqual(studio.errors, []);
});

test('the encoders load only when an export starts', async () => {
  await studio.reload();
  const vendor = () => studio.call(() => performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.includes('/vendor/')));
  assert.deepEqual(await vendor(), [], 'start-up fetches no encoder');
  await open(1);
  assert.ok((await exportFile({ format: 'gif', frames: '0-1' })).ok);
  assert.deepEqual((await vendor()).map((n) => n.split('/').pop()), ['gifenc.js']);
});
