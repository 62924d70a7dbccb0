// The JavaScript peers an app in this field would otherwise use, timed in one node process with
// our wasm kernels on the same strokes (scripts/bench peers):
// - fitting: fit-curve (Schneider's fitter in JS) and Paper.js Path.simplify against the core's
//   online fitter (what the studio runs while drawing) and its whole-stroke batch fit; time per
//   sample for one whole-stroke fit and for refitting while drawing as a JS app would (the whole
//   stroke so far, once per frame of 4 samples); segment counts; the largest distance from a
//   sample to the fitted curve, measured here the same way for all;
// - outlines: perfect-freehand's getStroke against the core's tessellation of the fitted stroke.
// Tolerances are in px for all: fit-curve and Paper.js compare squared distances with theirs, so
// they are given the square (the measured deviation shows they then hold the same bound).
import { createRequire } from 'node:module';
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadavg } from 'node:os';

const require = createRequire(import.meta.url);
const root = fileURLToPath(new URL('../', import.meta.url));
const fitCurve = require('fit-curve');
const paper = require('paper');
const { getStroke } = require('perfect-freehand');
paper.setup(new paper.Size(1, 1));  // Paper.js items need a project, even off-screen
const createPeerKernels = require(`${root}build/wasm/ink_peer_kernels.js`);

const SAMPLES_PER_FRAME = 4;
const TOLERANCES = [0.5, 1, 2];
const RUNS = 9;
const DRAWING_TOLERANCE = 1;  // the brush panel's default

// Median time (ms) of `runs` runs of `work`, after two unmeasured ones (JIT and wasm warm up).
function timeMs(work, runs = RUNS) {
  work(); work();
  const times = [];
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    work();
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  return times[runs >> 1];
}

const points = (packed) => {
  const out = [];
  for (let i = 0; i < packed.length; i += 4) out.push([packed[i], packed[i + 1], packed[i + 2]]);
  return out;
};

// Fitted curves as arrays of cubics [[x,y] x 4].
const cubicsOfPath = (flat) => {
  const out = [];
  for (let i = 0; i + 7 < flat.length; i += 6) {
    out.push([[flat[i], flat[i + 1]], [flat[i + 2], flat[i + 3]], [flat[i + 4], flat[i + 5]], [flat[i + 6], flat[i + 7]]]);
  }
  return out;
};
const cubicsOfPaper = (path) => path.curves.map((c) => {
  const [a, b, d, e] = c.points;
  return [[a.x, a.y], [b.x, b.y], [d.x, d.y], [e.x, e.y]];
});

function paperFit(pts, tolerance) {
  const path = new paper.Path({ segments: pts.map(([x, y]) => [x, y]), insert: false });
  path.simplify(tolerance * tolerance);
  return path;
}

// Largest distance from a sample to the curve, against 64 chords per cubic.
function maxDeviation(pts, cubics) {
  const poly = [];
  for (const [p0, p1, p2, p3] of cubics) {
    for (let k = poly.length ? 1 : 0; k <= 64; k++) {
      const t = k / 64, u = 1 - t;
      const a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
      poly.push([a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0], a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]]);
    }
  }
  if (poly.length < 2) return Infinity;
  let worst = 0;
  for (const [x, y] of pts) {
    let best = Infinity;
    for (let i = 0; i + 1 < poly.length; i++) {
      const [ax, ay] = poly[i], [bx, by] = poly[i + 1];
      const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
      const ex = ax + t * dx - x, ey = ay + t * dy - y;
      best = Math.min(best, ex * ex + ey * ey);
    }
    worst = Math.max(worst, best);
  }
  return Math.sqrt(worst);
}

// A JS app refitting the whole stroke so far at every frame while the pen moves.
function refitWhileDrawing(pts, fit) {
  for (let n = SAMPLES_PER_FRAME; n < pts.length; n += SAMPLES_PER_FRAME) fit(pts.slice(0, n));
  fit(pts);
}

function fitRows(k, strokes) {
  const rows = [];
  for (const tolerance of TOLERANCES) {
    for (const { name, packed } of strokes) {
      const pts = points(packed);
      const xy = pts.map(([x, y]) => [x, y]);
      const n = pts.length;
      const us = (ms) => (ms * 1000) / n;
      const fitters = [
        { fitter: 'ours online (wasm)', whole: () => k.fitOnline(packed, tolerance), drawing: null,
          cubics: () => cubicsOfPath(k.fitOnline(packed, tolerance)) },
        { fitter: 'ours batch (wasm)', whole: () => k.fitBatch(packed, tolerance), drawing: undefined,
          cubics: () => cubicsOfPath(k.fitBatch(packed, tolerance)) },
        { fitter: 'fit-curve', whole: () => fitCurve(xy, tolerance * tolerance),
          drawing: () => refitWhileDrawing(xy, (p) => fitCurve(p, tolerance * tolerance)),
          cubics: () => fitCurve(xy, tolerance * tolerance) },
        { fitter: 'Paper.js simplify', whole: () => paperFit(pts, tolerance),
          drawing: () => refitWhileDrawing(pts, (p) => paperFit(p, tolerance)),
          cubics: () => cubicsOfPaper(paperFit(pts, tolerance)) },
      ];
      for (const f of fitters) {
        const wholeMs = timeMs(f.whole);
        // Ours draws with the online fitter: its time while drawing is its whole-stroke time.
        // Refitting is quadratic in the stroke's length: timed at the default tolerance only,
        // 3 runs, which is enough to see the gap.
        const refit = f.drawing && tolerance === DRAWING_TOLERANCE;
        const drawingMs = f.drawing === null ? wholeMs : refit ? timeMs(f.drawing, 3) : NaN;
        const cubics = f.cubics();
        rows.push({ tolerance, stroke: name, samples: n, fitter: f.fitter, wholeUsPerSample: us(wholeMs),
          drawingUsPerSample: us(drawingMs), segments: cubics.length, maxDeviation: maxDeviation(pts, cubics) });
      }
    }
  }
  return rows;
}

function outlineRows(k, strokes) {
  const rows = [];
  const options = { size: 6, thinning: 0.6, smoothing: 0.5, streamline: 0.5, simulatePressure: false, last: true };
  // Warm both up on every stroke first: the first stroke timed was otherwise 10x slow in JS.
  for (let r = 0; r < 20; r++) {
    for (const { packed } of strokes) { getStroke(points(packed), options); k.fitAndOutline(packed, 1); }
  }
  for (const { name, packed } of strokes) {
    const pts = points(packed);
    const repeats = 20;
    // outline() fits once and tessellates `repeats` times: the fit's own time is taken off.
    const fitMs = timeMs(() => k.fitOnline(packed, 1));
    const tessellateMs = Math.max(0, (timeMs(() => k.outline(packed, 1, repeats)) - fitMs) / repeats);
    const bothMs = timeMs(() => k.fitAndOutline(packed, 1));
    const pfMs = timeMs(() => getStroke(pts, options));
    rows.push({ stroke: name, samples: pts.length, oursTessellateMs: tessellateMs, oursFitAndOutlineMs: bothMs,
      oursVertices: k.outline(packed, 1, 1), perfectFreehandMs: pfMs, perfectFreehandPoints: getStroke(pts, options).length });
  }
  return rows;
}

const f = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : '-');

function fitTable(rows) {
  const lines = ['| tolerance px | stroke (samples) | fitter | whole fit us/sample | refit while drawing us/sample | segments | max deviation px |',
    '|---|---|---|---|---|---|---|'];
  for (const r of rows) {
    lines.push(`| ${r.tolerance} | ${r.stroke} (${r.samples}) | ${r.fitter} | ${f(r.wholeUsPerSample, 3)} | ${f(r.drawingUsPerSample, 3)} | ${r.segments} | ${f(r.maxDeviation)} |`);
  }
  return lines.join('\n');
}

// Per fitter at each tolerance, over all strokes: time per sample of all samples together, the
// segment total, the worst deviation; and the peers' ratios to our online fitter.
function fitSummary(rows) {
  const lines = ['| tolerance px | fitter | whole fit us/sample | vs ours online | refit while drawing us/sample | vs ours online | segments (all strokes) | worst deviation px |',
    '|---|---|---|---|---|---|---|---|'];
  for (const tolerance of TOLERANCES) {
    const at = rows.filter((r) => r.tolerance === tolerance);
    const by = new Map();
    for (const r of at) {
      const s = by.get(r.fitter) ?? { samples: 0, whole: 0, drawing: 0, segments: 0, worst: 0 };
      s.samples += r.samples; s.whole += r.wholeUsPerSample * r.samples; s.drawing += r.drawingUsPerSample * r.samples;
      s.segments += r.segments; s.worst = Math.max(s.worst, r.maxDeviation);
      by.set(r.fitter, s);
    }
    const ours = by.get('ours online (wasm)');
    for (const [fitter, s] of by) {
      const whole = s.whole / s.samples, drawing = s.drawing / s.samples;
      lines.push(`| ${tolerance} | ${fitter} | ${f(whole, 3)} | ${f(whole / (ours.whole / ours.samples))}x | ${f(drawing, 3)} | ${f(drawing / (ours.drawing / ours.samples))}x | ${s.segments} | ${f(s.worst)} |`);
    }
  }
  return lines.join('\n');
}

function outlineTable(rows) {
  const lines = ['| stroke (samples) | ours: tessellate ms | ours: fit + outline ms | ours vertices | perfect-freehand ms | its outline points | perfect-freehand / ours fit + outline |',
    '|---|---|---|---|---|---|---|'];
  for (const r of rows) {
    lines.push(`| ${r.stroke} (${r.samples}) | ${f(r.oursTessellateMs, 4)} | ${f(r.oursFitAndOutlineMs, 4)} | ${r.oursVertices} | ${f(r.perfectFreehandMs, 4)} | ${r.perfectFreehandPoints} | ${f(r.perfectFreehandMs / r.oursFitAndOutlineMs)}x |`);
  }
  return lines.join('\n');
}

const k = await createPeerKernels();
const strokes = [...k.corpusNames().map((name) => ({ name, packed: k.corpusStroke(name) })),
  { name: 'long (synthetic)', packed: k.longStroke(2000) }];
const started = new Date().toISOString();
const load = loadavg()[0];
const fits = fitRows(k, strokes);
const outlines = outlineRows(k, strokes);
const text = [`Peers, node ${process.version}, ${started}, load average ${load.toFixed(2)} at the start, ${loadavg()[0].toFixed(2)} at the end`,
  '', '## Fitting, summary', '', fitSummary(fits), '', '## Fitting, per stroke', '', fitTable(fits),
  '', '## Outlines', '', outlineTable(outlines), ''].join('\n');
console.log(text);
mkdirSync(`${root}build/bench`, { recursive: true });
writeFileSync(`${root}build/bench/peers.json`, JSON.stringify({ started, load, fits, outlines }, null, 1));
writeFileSync(`${root}build/bench/peers.md`, text);
