// One exporter per format: each renders the frames of a job through the core (the same frames
// the player shows, at the camera's output size), encodes them and returns {name, blob}. The
// work is sliced one frame at a time, yielding to the page between frames, with progress and
// cancellation (a job's cancelled() is checked after every frame). Nothing here touches the
// project: a cancelled or failed export leaves it as it was.
import { gifLibrary, videoLibrary, zipLibrary } from './libraries.js';
import { canvasBlob, canvasPixels, ExportCancelled, ExportError, renderOutputFrame } from './output_canvas.js';
import { sequenceName } from './frame_range.js';

const yieldToPage = () => new Promise((resolve) => setTimeout(resolve, 0));

async function eachFrame(job, work) {
  const total = job.to - job.from + 1;
  for (let k = 0; k < total; ++k) {
    if (job.cancelled()) throw new ExportCancelled();
    await work(job.from + k, k);
    job.progress(k + 1, total);
    await yieldToPage();
  }
  if (job.cancelled()) throw new ExportCancelled();
}

async function png(job) {
  const canvas = renderOutputFrame(job.core, job.from);
  job.progress(1, 1);
  return { name: `${sequenceName(job.stem, job.from, 'png')}`, blob: await canvasBlob(canvas, 'image/png') };
}

async function zipOf(job, files) {
  const { zipSync } = await zipLibrary();
  // Stored, not deflated: PNGs are compressed already; SVG zips deflate.
  const bytes = zipSync(files, { level: job.format === 'svg-zip' ? 6 : 0, mtime: new Date(2000, 0, 1) });
  return new Blob([bytes], { type: 'application/zip' });
}

async function pngSequence(job) {
  const files = {};
  await eachFrame(job, async (frame) => {
    const blob = await canvasBlob(renderOutputFrame(job.core, frame), 'image/png');
    files[sequenceName(job.stem, frame, 'png')] = new Uint8Array(await blob.arrayBuffer());
  });
  return { name: `${job.stem}_png.zip`, blob: await zipOf(job, files) };
}

function svgText(core, frame) {
  const r = core.svgOfFrame(frame);
  if (!r.ok) throw new ExportError(r.error);
  return r.value;
}

async function svg(job) {
  const text = svgText(job.core, job.from);
  job.progress(1, 1);
  return { name: sequenceName(job.stem, job.from, 'svg'), blob: new Blob([text], { type: 'image/svg+xml' }) };
}

async function svgSequence(job) {
  const files = {};
  const encoder = new TextEncoder();
  await eachFrame(job, async (frame) => {
    files[sequenceName(job.stem, frame, 'svg')] = encoder.encode(svgText(job.core, frame));
  });
  return { name: `${job.stem}_svg.zip`, blob: await zipOf(job, files) };
}

// GIF keeps 256 colours a frame: one palette for the whole animation (steady colours, smaller
// file; quantised from frames sampled across it) or one per frame (truer colours per frame).
async function gif(job) {
  const { GIFEncoder, quantize, applyPalette } = await gifLibrary();
  const transparent = job.output.background === 'transparent';
  const format = transparent ? 'rgba4444' : 'rgb565';
  const options = { format, oneBitAlpha: transparent };
  const delay = Math.round(1000 / job.fps);
  let palette = null;
  if (job.palette !== 'frame') {
    const samples = [];
    const total = job.to - job.from + 1;
    const picks = new Set([0, Math.floor(total / 4), Math.floor(total / 2), Math.floor((3 * total) / 4), total - 1]);
    for (const k of picks) samples.push(canvasPixels(renderOutputFrame(job.core, job.from + k)).slice());
    const all = new Uint8ClampedArray(samples.reduce((n, s) => n + s.length, 0));
    let at = 0;
    for (const s of samples) { all.set(s, at); at += s.length; }
    palette = quantize(all, 256, options);
  }
  const encoder = GIFEncoder();
  const { width, height } = job.output;
  await eachFrame(job, async (frame, k) => {
    const rgba = canvasPixels(renderOutputFrame(job.core, frame));
    const own = palette ?? quantize(rgba, 256, options);
    const index = applyPalette(rgba, own, format);
    const transparentIndex = transparent ? own.findIndex((c) => c[3] === 0) : -1;
    encoder.writeFrame(index, width, height, {
      palette: k === 0 || !palette ? own : undefined, delay, repeat: 0,
      transparent: transparentIndex >= 0, transparentIndex: Math.max(0, transparentIndex),
    });
  });
  encoder.finish();
  return { name: `${job.stem}.gif`, blob: new Blob([encoder.bytes()], { type: 'image/gif' }) };
}

const VIDEO = {
  webm: { codec: 'vp9', name: 'WebM (VP9)', type: 'video/webm', extension: 'webm', format: (mb) => new mb.WebMOutputFormat() },
  mp4: { codec: 'avc', name: 'MP4 (H.264)', type: 'video/mp4', extension: 'mp4', format: (mb) => new mb.Mp4OutputFormat() },
};

// Frame-exact video: each frame rendered, then handed to the encoder with its own timestamp
// (k / fps), never recorded in real time.
async function video(job) {
  const kind = VIDEO[job.format];
  const mb = await videoLibrary();
  const { width, height } = job.output;
  if (typeof VideoEncoder === 'undefined')
    throw new ExportError(`this browser has no video encoder (WebCodecs): export a PNG sequence or a GIF instead`);
  if (!(await mb.canEncodeVideo(kind.codec, { width, height })))
    throw new ExportError(`this browser cannot encode ${kind.name} at ${width}x${height}: try WebM, a PNG sequence or a GIF`);
  const target = new mb.BufferTarget();
  const output = new mb.Output({ format: kind.format(mb), target });
  const canvas = renderOutputFrame(job.core, job.from);
  // A transparent background stays transparent in WebM (VP9 keeps alpha); MP4 (H.264) has none.
  const alpha = job.output.background === 'transparent' && job.format === 'webm' ? 'keep' : 'discard';
  const source = new mb.CanvasSource(canvas, { codec: kind.codec, quality: mb.QUALITY_HIGH, alpha });
  output.addVideoTrack(source, { frameRate: job.fps });
  await output.start();
  try {
    await eachFrame(job, async (frame, k) => {
      renderOutputFrame(job.core, frame);
      await source.add(k / job.fps, 1 / job.fps);
    });
    await output.finalize();
  } catch (e) {
    await output.cancel().catch(() => {});
    throw e;
  }
  return { name: `${job.stem}.${kind.extension}`, blob: new Blob([target.buffer], { type: kind.type }) };
}

async function lottie(job) {
  const { core } = job;
  let r = core.beginLottie();
  if (!r.ok) throw new ExportError(r.error);
  try {
    for (;;) {
      if (job.cancelled()) throw new ExportCancelled();
      r = core.addLottieFrames(2);
      if (!r.ok) throw new ExportError(r.error);
      job.progress(r.value, job.frameCount);
      if (r.value >= job.frameCount) break;
      await yieldToPage();
    }
    const done = core.finishLottie();
    if (!done.ok) throw new ExportError(done.error);
    return { name: `${job.stem}.json`, blob: new Blob([done.value], { type: 'application/json' }) };
  } catch (e) {
    core.cancelLottie();
    throw e;
  }
}

/// The formats File -> Export offers, in its order. `range`: whether it takes a frame range
/// (single-frame formats export the first frame of the range, the current frame by default).
export const FORMATS = Object.freeze({
  png: { label: 'PNG image (one frame)', range: false, run: png },
  'png-zip': { label: 'PNG sequence (zip)', range: true, run: pngSequence },
  gif: { label: 'Animated GIF', range: true, run: gif },
  webm: { label: 'WebM video (VP9)', range: true, run: video },
  mp4: { label: 'MP4 video (H.264)', range: true, run: video },
  svg: { label: 'SVG image (one frame)', range: false, run: svg },
  'svg-zip': { label: 'SVG sequence (zip)', range: true, run: svgSequence },
  lottie: { label: 'Lottie animation (JSON, whole timeline)', range: false, run: lottie },
});

/// Runs one export. job: {core, format, from, to, fps, frameCount, output, stem, palette,
/// progress(done, total), cancelled()}. Resolves to {name, blob}; rejects with ExportError (a
/// message for the animator) or ExportCancelled.
export function runExport(job) {
  const f = FORMATS[job.format];
  if (!f) return Promise.reject(new ExportError(`no export format "${job.format}"`));
  return f.run(job);
}
