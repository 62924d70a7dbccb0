// Regenerates public/examples/airplane.inkbetween.json through the wasm core (after building the
// app module): `node web/tools/make_airplane_example.mjs`.
// The dissertation's airplane (figs. 3.10-3.11): a non-deformable object that only turns and
// moves, for which level 1 suffices. Its extremes are eight views round the Y axis, every 45
// degrees (side, three-quarter, tail-on, front, ...), each drawn with synthetic pen strokes
// along the silhouettes of the plane's solid parts seen from there (fuselage, wings, tailplane,
// fin, canopy, spinner, the propeller's disc, a hole in the middle of the view), back to front
// by depth. The instance flies a circuit round the middle of the shot, nose along its path, so
// it is seen from every side, large as it passes near the camera and smaller far away.
import { loadCore } from '../test/support/load_core.mjs';
import { CHANNELS, extreme, keys, modelProject, open, rad, view, write } from './model_drawing.mjs';
import { hull, startAt } from './silhouette.mjs';

const core = await loadCore();
core.resize(1000, 700, 1);
const PAN = [500, 350];  // the model's origin (the plane's middle) on the screen while drawing
const INK = '#2d2a2e';
const S = 0.75;  // model px per unit below
const PITCH = 20;  // every view is drawn from 20 degrees above, as the camera sees the plane

// Model axes: nose along +x, up is -y, the left wing along -z. At Y = 0 the plane is seen from
// its left side, nose to the right; at 90 from behind; at 270 from the front.
const fuselageSections = [[-150, 6, -10], [-80, 18, -4], [0, 30, 0], [60, 32, 0], [110, 26, 2], [130, 8, 2]];
const ringX = (x, r, y, n = 24) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n;
  return [x, y + r * Math.sin(a), r * Math.cos(a)];
});
const box = (pts, t) => pts.flatMap(([x, y, z]) => [[x, y - t, z], [x, y + t, z]]);
const slab = (pts, t) => pts.flatMap(([x, y, z]) => [[x, y, z - t], [x, y, z + t]]);
const wing = (s) => box([[-32, 10, s * 28], [48, 10, s * 28], [28, -4, s * 235], [-12, -4, s * 235]], 4);
const tailplane = (s) => box([[-152, -8, s * 6], [-112, -8, s * 6], [-128, -10, s * 80], [-148, -10, s * 80]], 2.5);

const PARTS = [
  { id: 'fuselage', pts: fuselageSections.flatMap(([x, r, y]) => ringX(x, r, y)), fill: '#f1e4c6' },
  { id: 'canopy', pts: Array.from({ length: 60 }, (_, i) => {
    const a = (2 * Math.PI * (i % 20)) / 20, k = Math.floor(i / 20) / 2;
    return [20 + 38 * Math.cos(a), -26 - 22 * k * Math.abs(Math.sin(a)) - 2, 17 * Math.sin(a) * (1 - 0.4 * k)];
  }), fill: '#9fcbe9', over: 'fuselage' },
  { id: 'wing-left', pts: wing(-1), fill: '#d6533d' },
  { id: 'wing-right', pts: wing(1), fill: '#d6533d' },
  { id: 'tailplane-left', pts: tailplane(-1), fill: '#d6533d' },
  { id: 'tailplane-right', pts: tailplane(1), fill: '#d6533d' },
  { id: 'fin', pts: slab([[-152, -8, 0], [-100, -8, 0], [-126, -84, 0], [-150, -84, 0]], 2.5), fill: '#d6533d' },
  { id: 'spinner', pts: [...ringX(128, 13, 2), [152, 2, 0]], fill: '#d6533d' },
];

/// Every curve of the plane seen at Y rotation `yaw`, drawn about the model's origin.
function planeCurves(yaw) {
  const v = view(yaw, PITCH, [0, 0]);
  const scale = (pts) => pts.map(([x, y]) => [S * x, S * y]);
  const curves = PARTS.map((p) => {
    const projected = p.pts.map(v.project);
    const depth = projected.reduce((s, q) => s + q[2], 0) / projected.length;
    const outline = startAt(hull(projected.map((q) => q.slice(0, 2))), v.project([0, -200, 0]), { spacing: 1 });
    return { id: p.id, points: scale(outline), closed: true, colour: INK, fill: p.fill, width: 3, depth, over: p.over };
  });
  // The canopy sits on the fuselage; the propeller turns too fast to see: a faint disc through
  // which the plane behind it shows.
  for (const c of curves) if (c.over) c.depth = curves.find((o) => o.id === c.over).depth - 1;
  const disc = (r) => Array.from({ length: 36 }, (_, i) => { const a = (2 * Math.PI * i) / 36; return v.project([140, 2 + r * Math.sin(a), r * Math.cos(a)]); });
  const nose = v.project([140, 2, 0]);
  curves.push({ id: 'propeller', points: scale(disc(66)), closed: true, colour: '#8d8a90', fill: '#c9c6cc', fillAlpha: 0.35, width: 1.2,
    depth: nose[2] - 0.5 });
  // Roundels on each side of the fuselage, shown on the side that faces the viewer.
  for (const s of [-1, 1]) {
    const centre = [-64, -2, s * 22];
    const pts = Array.from({ length: 24 }, (_, i) => { const a = (2 * Math.PI * i) / 24; return v.project([centre[0] + 13 * Math.cos(a), centre[1] + 13 * Math.sin(a), centre[2] + s * 2]); });
    const n = v.turn([0, 0, s]);
    curves.push({ id: `roundel-${s < 0 ? 'left' : 'right'}`, points: scale(pts), closed: true, colour: '#1f3f7a', fill: '#2f5fae', width: 2,
      depth: curves[0].depth - 2, visible: n[2] < -0.25 });
  }
  return curves;
}

export const PLANE_YAWS = [0, 45, 90, 135, 180, 225, 270, 315];
const extremes = PLANE_YAWS.map((yaw, i) => extreme(core, `view-${yaw}`, [yaw, PITCH], planeCurves(yaw), PAN));
const ids = extremes[0].curves.map((c) => c.id);
const model = { id: 'airplane', name: 'airplane', blend: 'linear', channels: CHANNELS, extremes,
  parts: [{ id: 'body', name: 'body', curves: ids.filter((id) => !id.includes('wing') && !id.includes('tailplane')) },
    { id: 'wings', name: 'wings', curves: ids.filter((id) => id.includes('wing') || id.includes('tailplane')) }] };
const project = modelProject('airplane', [model], 96);
// A long lens (5000 px from the circuit's middle, zoom 5: scale 1 there) looking down by PITCH,
// so that the plane is seen from within a few degrees of the extremes' angle wherever it is in
// the shot while its depth still scales it; placed so the middle is the middle of the frame.
const CX = 640, CY = 360, RX = 400, RZ = 560, FRAMES = 96, ZC = 0;
{
  const w = [0, Math.sin(rad(PITCH)), Math.cos(rad(PITCH))], u = [0, Math.cos(rad(PITCH)), -Math.sin(rad(PITCH))];
  const position = [0, 1, 2].map((k) => [CX, CY, ZC][k] - 5000 * w[k] - 640 * [1, 0, 0][k] - CY * u[k]);
  project.scene.camera = { position, orientation: [0, -PITCH, 0], zoom: 5 };
}
const [inst] = open(core, project);

// The circuit: round (640, 330) on the ground plan, nearer the camera at the bottom of the loop;
// a key every 6 frames (Kochanek-Bartels through them: smooth, no stops), the nose along the path.
const track = { 'position.x': [], 'position.y': [], 'position.z': [], yaw: [] };
for (let f = 0; f <= FRAMES; f += 6) {
  const t = (2 * Math.PI * f) / FRAMES - Math.PI / 2;
  const x = CX + RX * Math.cos(t), z = ZC + RZ * Math.sin(t), y = CY + 50 * Math.sin(2 * t);
  const vx = -RX * Math.sin(t), vz = RZ * Math.cos(t);
  // Channel yaw a draws the nose along (cos a, sin a) in (x, z), and an instance turned by a shows a.
  let heading = (Math.atan2(vz, vx) * 180) / Math.PI;
  const last = track.yaw.at(-1)?.[1];
  while (last !== undefined && heading < last - 180) heading += 360;
  while (last !== undefined && heading > last + 180) heading -= 360;
  track['position.x'].push([Math.min(f, FRAMES - 1), x, 'tcb']);
  track['position.y'].push([Math.min(f, FRAMES - 1), y, 'tcb']);
  track['position.z'].push([Math.min(f, FRAMES - 1), z, 'tcb']);
  track.yaw.push([Math.min(f, FRAMES - 1), heading, 'tcb']);
}
for (const [property, list] of Object.entries(track)) keys(core, inst, property, list);
write(core, 'airplane', `(a circuit of ${FRAMES} frames)`);
