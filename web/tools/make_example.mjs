// Regenerates public/examples/bouncing-ball.inkbetween.json by drawing it through the wasm
// core with synthetic pen strokes (so the example is always in the current file format):
// `node web/tools/make_example.mjs` after building the app module.
import { writeFileSync } from 'node:fs';

import { Phase, RecordQueue } from '../src/records.js';
import { loadCore, root } from '../test/support/load_core.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);

/// One pen stroke through `points` [[x, y, pressure]], 4 ms apart, as a digitiser reports it.
function pen(points) {
  const q = new RecordQueue();
  points.forEach(([x, y, p], i) => q.push(i === 0 ? Phase.Down : Phase.Move, 1, 0, x, y, p, 0, 0, i * 4));
  const [x, y, p] = points.at(-1);
  q.push(Phase.Up, 1, 0, x, y, p, 0, 0, points.length * 4);
  const { data, count } = q.take();
  core.pointer(data, count);
  core.frame();
}

const swell = (t) => 0.25 + 0.65 * Math.sin(Math.PI * t);

function ellipse(cx, cy, rx, ry, tiltDeg = 0, n = 90) {
  const c = Math.cos((tiltDeg * Math.PI) / 180), s = Math.sin((tiltDeg * Math.PI) / 180);
  const pts = [];
  for (let i = 0; i <= n; i++) {
    const a = -Math.PI / 2 + (i / n) * 2 * Math.PI * 1.03;  // overlap the start a little
    const x = rx * Math.cos(a), y = ry * Math.sin(a);
    pts.push([cx + x * c - y * s, cy + x * s + y * c, swell(i / n)]);
  }
  return pts;
}

function path(f, n = 80) {
  return Array.from({ length: n + 1 }, (_, i) => { const t = i / n; return [...f(t), swell(t)]; });
}

const colour = (hex) => core.setBrushColor(...[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255), 1);

// The ground.
colour('#6b6f78');
core.setWidthRange(0.6, 3);
pen(path((t) => [80 + 840 * t, 560 + 2 * Math.sin(t * 9)]));

// The arc of the bounce through the ball's centres, as an animator's light guide line: a fall
// from the top at the left, contact on the ground, a lower rise to the right.
const arc = (x) => (x < 490 ? 200 + 338 * ((x - 150) / 340) ** 2 : 300 + 238 * ((800 - x) / 310) ** 2);
colour('#9aa7c7');
core.setWidthRange(0.4, 1.6);
pen(path((t) => { const x = 150 + 650 * t; return [x, arc(x)]; }, 160));

// The ball's extremes: round at the top, stretched along the arc while falling and rising,
// squashed on contact with the ground.
colour('#1c1c22');
core.setWidthRange(0.8, 5.5);
pen(ellipse(150, 200, 36, 36));
pen(ellipse(360, arc(360), 29, 43, -39));
pen(ellipse(490, 538, 50, 22));
pen(ellipse(660, arc(660), 30, 41, 55));
pen(ellipse(800, 300, 36, 36));

// Speed lines trailing the falling ball.
core.setWidthRange(0.4, 2.5);
const back = [-0.63, -0.77];  // unit vector back along the fall at x = 360
for (const off of [-16, 0, 16]) {
  const x0 = 360 + back[0] * 58 + back[1] * off, y0 = arc(360) + back[1] * 58 - back[0] * off;
  pen(path((t) => [x0 + back[0] * 50 * t, y0 + back[1] * 50 * t], 20));
}

const project = JSON.parse(core.saveProject());
project.name = 'bouncing-ball';
const out = `${root}public/examples/bouncing-ball.inkbetween.json`;
writeFileSync(out, `${JSON.stringify(project)}\n`);
const check = core.loadProject(JSON.stringify(project));
console.log(`wrote ${out}: ${core.stats().strokes} strokes, loads back: ${check.ok}`);
