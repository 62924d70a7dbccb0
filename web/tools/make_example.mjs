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

// The arc of the bounce, as an animator's light guide line.
colour('#9aa7c7');
core.setWidthRange(0.4, 1.6);
pen(path((t) => [140 + 700 * t, 560 - 36 - 380 * 4 * t * (1 - t) * (t < 0.5 ? 1 : 0.62 + 0.38 * (1 - t) / 0.5)], 120));

// The ball's extremes: up high round, falling stretched, squashed on contact.
colour('#1c1c22');
core.setWidthRange(0.8, 5.5);
pen(ellipse(150, 200, 36, 36));
pen(ellipse(300, 380, 30, 42, -28));
pen(ellipse(490, 538, 50, 22));
pen(ellipse(650, 390, 31, 40, 25));
pen(ellipse(800, 300, 36, 36));

// Speed lines behind the falling ball.
core.setWidthRange(0.4, 2.5);
for (const [x, y] of [[262, 320], [250, 345], [270, 300]]) pen(path((t) => [x - 40 * t, y - 60 * t], 20));

const project = JSON.parse(core.saveProject());
project.name = 'bouncing-ball';
const out = `${root}public/examples/bouncing-ball.inkbetween.json`;
writeFileSync(out, `${JSON.stringify(project)}\n`);
const check = core.loadProject(JSON.stringify(project));
console.log(`wrote ${out}: ${core.stats().strokes} strokes, loads back: ${check.ok}`);
