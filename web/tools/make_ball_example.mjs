// Regenerates public/examples/bouncing-ball.inkbetween.json through the wasm core (after
// building the app module): `node web/tools/make_ball_example.mjs`.
// The classic exercise: a ball dropped at the left bounces five times across the floor, lower
// each time, and rolls to a stop. The ball is a model with a custom channel "squash": extremes
// stretched (-1), round (0) and squashed (+1), drawn standing on its contact point (the model's
// origin), so the position keys say where it touches the floor. Its height is keyed at the tops
// (Kochanek-Bartels, flat: slow in and out at the top) and at the contacts (tension -1,
// continuity -1: a corner with twice the chord's speed, which makes each arc a parabola, as
// gravity does); the squash channel stretches it through each fall, squashes it on the frame of
// contact and stretches it again as it leaves. A shadow (a model whose "height" channel shrinks
// and fades it) follows it on the floor. The camera at rest frames the floor (to the frame's edges) and every bounce.
import { loadCore } from '../test/support/load_core.mjs';
import { CHANNELS, extreme, keys, modelProject, open, write } from './model_drawing.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);

export const FLOOR = 610, RADIUS = 46;
const INK = '#3a2320';

const ellipse = (cx, cy, rx, ry, n = 48) => Array.from({ length: n }, (_, i) => {
  const a = Math.PI / 2 + (2 * Math.PI * i) / n;  // from the bottom, so every extreme starts at the contact
  return [cx + rx * Math.cos(a), cy + ry * Math.sin(a)];
});

/// The ball at `squash` (-1 stretched, 0 round, +1 squashed), its area kept: standing on (0, 0).
function ballCurves(squash) {
  const k = squash < 0 ? 1 + 0.42 * -squash : 1 / (1 + 0.75 * squash);  // height / diameter
  const ry = RADIUS * k, rx = RADIUS / Math.sqrt(k);
  return [
    { id: 'ball', points: ellipse(0, -ry, rx, ry), closed: true, colour: INK, fill: '#d9483b', width: 4, depth: 10 },
    { id: 'highlight', points: ellipse(-0.38 * rx, -ry - 0.42 * ry, 0.26 * rx, 0.17 * ry, 24), closed: true, colour: '#f7c7bd',
      fill: '#fbe2db', width: 1, depth: 5 },
    { id: 'band', points: Array.from({ length: 13 }, (_, i) => { const t = i / 12 - 0.5; return [rx * 0.92 * 2 * t, -ry + ry * 0.28 * (1 - 4 * t * t) + ry * 0.1]; }),
      closed: false, colour: '#7d1f18', width: 3, depth: 6 },
  ];
}

const squashChannel = { id: 'squash', name: 'squash', kind: 'custom', min: -1, max: 1, default: 0 };
const heightChannel = { id: 'height', name: 'height', kind: 'custom', min: 0, max: 1, default: 0 };
const ball = {
  id: 'ball', name: 'ball', blend: 'linear', channels: [...CHANNELS, squashChannel],
  parts: [{ id: 'ball-part', name: 'ball', curves: ['ball', 'highlight', 'band'] }],
  extremes: [[-1, 'stretched'], [0, 'round'], [1, 'squashed']].map(([s, name]) => extreme(core, name, [0, 0, s], ballCurves(s))),
};
const shadowAt = (h) => [{ id: 'shadow', points: ellipse(0, 0, 58 - 30 * h, 9 - 4 * h), closed: true, colour: '#b9b2a8', fill: '#cfc8bd', width: 1, depth: 0 }];
const shadow = {
  id: 'shadow', name: 'shadow', blend: 'linear', channels: [...CHANNELS, heightChannel],
  parts: [{ id: 'shadow-part', name: 'shadow', curves: ['shadow'] }],
  extremes: [extreme(core, 'on-floor', [0, 0, 0], shadowAt(0)), extreme(core, 'high', [0, 0, 1], shadowAt(1))],
};
const floor = {
  id: 'floor', name: 'floor', blend: 'linear', channels: CHANNELS,
  parts: [{ id: 'floor-part', name: 'floor', curves: ['floor', 'floor-line'] }],
  extremes: [extreme(core, 'floor-extreme', [0, 0], [
    { id: 'floor', points: [[0, 0], [1280, 0], [1280, 720 - FLOOR], [0, 720 - FLOOR]], closed: true, colour: '#e9e4dc', fill: '#efebe4', width: 1, depth: 1 },
    { id: 'floor-line', points: Array.from({ length: 65 }, (_, i) => [20 * i, 1.5 * Math.sin(i * 0.9)]), closed: false, colour: '#6b6f78', width: 3, depth: 0 },
  ])],
};

const project = modelProject('bouncing-ball', [ball, shadow, floor], 96);
const [floorInst, shadowInst, ballInst] = open(core, project, ['floor', 'shadow', 'ball']);
core.setProperty(floorInst, 'position.y', FLOOR);
core.setProperty(shadowInst, 'position.y', FLOOR);

// Timing: each fall takes sqrt(2h / g) frames; the horizontal speed is constant until the roll.
const HEIGHTS = [400, 250, 150, 80, 36, 12], G = 5.6, SPEED = 8.4, X0 = 150;
const y = [], squash = [], height = [], x = [];
let f = 0;
const top = [0, 0, 0], corner = [-1, -1, 0];  // TCB at the tops and at the contacts
HEIGHTS.forEach((h, i) => {
  const fall = Math.max(2, Math.round(Math.sqrt((2 * h) / G)));
  const amount = Math.min(1, Math.sqrt(h / HEIGHTS[0]) * 1.1);
  y.push([f, FLOOR - h, 'tcb', ...top]);
  height.push([f, h / HEIGHTS[0], 'tcb', ...top]);
  squash.push([f, 0, 'linear']);
  const contact = f + fall;
  y.push([contact, FLOOR, 'tcb', ...corner]);
  height.push([contact, 0, 'tcb', ...corner]);
  squash.push([contact - 1, -amount, 'linear'], [contact, amount, 'linear'], [contact + 1, -0.7 * amount, 'linear']);
  x.push([f, X0 + SPEED * f, 'tcb', 0, 0, 0]);
  f = contact + (i + 1 < HEIGHTS.length ? Math.round(Math.sqrt((2 * HEIGHTS[i + 1]) / G)) : 0);
  if (i + 1 === HEIGHTS.length) {
    squash.push([contact + 3, 0, 'linear']);
    x.push([contact, X0 + SPEED * contact, 'tcb', 0, 0, 0], [contact + 22, X0 + SPEED * contact + 90, 'tcb', 1, 0, 0]);
  }
});
keys(core, ballInst, 'position.y', y);
keys(core, ballInst, 'position.x', x);
keys(core, shadowInst, 'position.x', x);
keys(core, ballInst, 'channel:squash', squash);
keys(core, shadowInst, 'channel:height', height);
write(core, 'bouncing-ball', `(${HEIGHTS.length} bounces, ${x.at(-1)[0] + 1} frames used)`);
