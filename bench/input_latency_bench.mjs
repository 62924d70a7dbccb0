// Input to ink in the real browser (headless Chromium, software GL): from a pen sample's
// timestamp (the browser's, as the pointer event carries it) to the frame that shows it, in the
// 10,000-stroke sheet and, for contrast, on empty paper. The pen is a digitiser at 240 Hz: pen
// events through the DevTools protocol (Input.dispatchMouseEvent, pointerType 'pen', pressure and
// tilt), sent in real time, strokes of one second with pauses between, as an animator draws.
// The page records each sample's way (web/src/ink_latency.js, window.inkbetween.inkLatency()):
// the wait for the display's next frame, the page's work in that frame (ours: the core's pointer
// batch and frame, the GL calls issued, the panels), and the browser's rendering update after it
// (paint, commit: with software GL, the GL's own work shows here). Also the display frame of
// headless Chromium, from requestAnimationFrame. Budget (issue 19): p99 <= one display frame at
// 60 Hz (16.7 ms). Run by `scripts/bench input`; figures as JSON lines.
import { bigSheetText } from './big_sheet.mjs';
import { startStudio } from '../web/e2e/support/studio_page.mjs';

const RATE_HZ = 240;
const STROKES = Number(process.env.STROKES ?? 16);
const STROKE_MS = 1000;

const text = await bigSheetText();
const run = await startStudio({ width: 1400, height: 900 });
const { studio } = run;
const page = studio.page;
const figure = (name, value, unit, note) => console.log(JSON.stringify({ kernel: 'browser-input', name, value: +value.toFixed(2), unit, note }));
const sleepUntil = (t) => new Promise((ok) => setTimeout(ok, Math.max(0, t - performance.now())));

/// The display's frame in this headless browser: intervals between animation frames while the
/// page draws nothing.
async function displayFrame() {
  return page.evaluate(async () => {
    const times = [];
    for (let i = 0; i < 121; i++) times.push(await new Promise(requestAnimationFrame));
    const d = times.slice(1).map((t, i) => t - times[i]).sort((a, b) => a - b);
    return { median: d[d.length >> 1], p95: d[Math.floor(0.95 * d.length)] };
  });
}

/// The software GL's own pace: intervals between animation frames while the page redraws the
/// unchanged paper in each (no input, so no core work to speak of).
async function redrawPace() {
  return page.evaluate(async () => {
    const times = [];
    for (let i = 0; i < 31; i++) times.push(await new Promise((ok) => requestAnimationFrame((t) => { window.inkbetween.renderNow(); ok(t); })));
    const d = times.slice(1).map((t, i) => t - times[i]).sort((a, b) => a - b);
    return { median: d[d.length >> 1], p95: d[Math.floor(0.95 * d.length)] };
  });
}

/// One pen stroke of STROKE_MS at RATE_HZ across the canvas, a wave with pressure and tilt
/// changing along it; moves are not awaited (a digitiser does not wait for the page).
async function penStroke(k) {
  const { box, cdp } = studio;
  const n = Math.round((STROKE_MS * RATE_HZ) / 1000);
  const y0 = box.height * (0.1 + 0.1 * (k % 9));
  const at = (i) => {
    const t = i / n;
    return { x: box.x + box.width * (0.08 + 0.84 * t), y: box.y + y0 + 30 * Math.sin(6 * t + k),
      force: 0.3 + 0.5 * Math.sin(Math.PI * t), tiltX: 20 - 30 * t, tiltY: -10 };
  };
  const send = (type, p, buttons) => cdp.send('Input.dispatchMouseEvent', {
    type, x: p.x, y: p.y, button: 'left', buttons, clickCount: 1, pointerType: 'pen', force: p.force, tiltX: p.tiltX, tiltY: p.tiltY,
  });
  const sent = [send('mousePressed', at(0), 1)];
  const t0 = performance.now();
  for (let i = 1; i <= n; i++) {
    await sleepUntil(t0 + (i * 1000) / RATE_HZ);
    sent.push(send('mouseMoved', at(i), 1));
  }
  sent.push(send('mouseReleased', at(n), 0));
  await Promise.all(sent);
}

/// Draws the strokes and reads what the page recorded.
async function draw(label) {
  await studio.call((ib) => { ib.setTool('pen'); ib.inkLatency({ clear: true }); });
  await studio.settle();
  const started = performance.now();
  for (let k = 0; k < STROKES; k++) {
    await penStroke(k);
    await new Promise((ok) => setTimeout(ok, 250));
  }
  await studio.settle();
  const f = await studio.call((ib) => ib.inkLatency());
  const seconds = (performance.now() - started) / 1000;
  const ms = (s) => `p50 ${s.p50.toFixed(1)}, p95 ${s.p95.toFixed(1)}, p99 ${s.p99.toFixed(1)}, max ${s.max.toFixed(1)} ms`;
  figure(`${label}: sample to frame shown, p99`, f.shown.p99, 'ms', `${f.samples} samples in ${f.frames} frames (${(f.frames / seconds).toFixed(0)} drawing frames/s over ${seconds.toFixed(0)} s, pauses included): ${ms(f.shown)}`);
  figure(`${label}: sample to frame shown, p50`, f.shown.p50, 'ms', ms(f.shown));
  figure(`${label}: newest sample of each frame to shown, p99`, f.newest.p99, 'ms', `the pointer event as dispatched (its coalesced samples came before it): ${ms(f.newest)}`);
  figure(`${label}: wait for the frame, p99`, f.wait.p99, 'ms', `from the sample to the start of the page's frame that takes it: ${ms(f.wait)}`);
  figure(`${label}: page's work per frame, p99`, f.work.p99, 'ms', `pointer batch, core frame, GL calls issued, panels: ${ms(f.work)}`);
  figure(`${label}: core and panels per frame, p99`, f.computing.p99, 'ms', `ours alone (stats().coreFrameMs + panelsMs; the rest of the page's work is issuing GL calls): ${ms(f.computing)}`);
  figure(`${label}: browser's rendering update after the frame, p99`, f.present.p99, 'ms', `paint and commit of the frame (software GL): ${ms(f.present)}`);
  return f;
}

try {
  const idle = await displayFrame();
  figure('display frame (headless, idle)', idle.median, 'ms', `median interval between animation frames, p95 ${idle.p95.toFixed(1)} ms (${(1000 / idle.median).toFixed(1)} Hz)`);
  const emptyPace = await redrawPace();
  figure('empty paper redrawn every frame, no input', emptyPace.median, 'ms', `median interval between animation frames while each redraws the paper, p95 ${emptyPace.p95.toFixed(1)} ms`);
  await draw('empty paper');
  await studio.call((ib) => ib.newProject());
  const opened = await studio.call((ib, t) => ib.loadProject(t), text);
  if (!opened.ok) throw new Error(opened.error);
  await studio.call((ib) => ib.setView({ panX: 0, panY: 0, zoom: 0.85, rotation: 0 }));
  const strokes = await studio.call((ib) => ib.stats().strokes);
  if (strokes !== 10000) throw new Error(`the sheet has ${strokes} strokes`);
  const loaded = await displayFrame();
  figure('display frame (headless, 10,000 strokes shown, idle)', loaded.median, 'ms', `median interval between animation frames, p95 ${loaded.p95.toFixed(1)} ms`);
  const pace = await redrawPace();
  figure('10,000-stroke sheet redrawn every frame, no input', pace.median, 'ms', `median interval between animation frames while each redraws the unchanged sheet (the software GL's pace), p95 ${pace.p95.toFixed(1)} ms`);
  await draw('10,000-stroke sheet');
  const errors = studio.errors;
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
} finally {
  await run.close();
}
