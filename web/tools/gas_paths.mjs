// The phenomena of the gas examples (dissertation 9.3.1): a phenomenon model whose extremes hold
// its animation path (two boundary strokes drawn in the direction of travel, the "fat free-form
// shape" between them) and its acceleration curve, over yaw, pitch and the channel "age"
// (fig. 9.1: the path at t0, t1, t2), as the Gas section's "New phenomenon" makes one; and the
// saved form of its GasSpec (file format 10, docs/file-format.md).
import { extreme } from './model_drawing.mjs';
import { GAS_CHANNELS } from './gas_components.mjs';

const PAN = [100, 300];  // the field's points, some above its top, on the screen while drawn
const INK = { a: '#3568c9', b: '#c9453a', acceleration: '#2e8b46' };  // the path's pencils

/// The two boundaries round a centre line (picture px, from where particles enter to where
/// they leave): offset by +-halfWidth(u) across it, u = 0..1 along it. A on the left of travel.
export function boundariesAbout(centre, halfWidth) {
  const n = centre.length, a = [], b = [];
  centre.forEach(([x, y], i) => {
    const [p, q] = [centre[Math.max(0, i - 1)], centre[Math.min(n - 1, i + 1)]];
    const len = Math.hypot(q[0] - p[0], q[1] - p[1]) || 1;
    const nx = -(q[1] - p[1]) / len, ny = (q[0] - p[0]) / len;  // the left of travel (y down)
    const w = halfWidth(i / (n - 1));
    a.push([x - nx * w, y - ny * w]);
    b.push([x + nx * w, y + ny * w]);
  });
  return { a, b };
}

/// A polyline of `n` points through f(u), u = 0..1.
export const along = (f, n = 16) => Array.from({ length: n }, (_, i) => f(i / (n - 1)));

/// An acceleration curve drawn at `at` (picture px, out of the way: it is never drawn in the
/// frame), `width` px from the first point to the last (the whole path), its height above the
/// first point at each distance the speed factor's rise (docs/gas.md, "Acceleration curve"):
/// `rise(s)` in px (negative: slower), s = 0..1.
export function accelerationCurve(at, width, rise, n = 12) {
  return along((s) => [at[0] + width * s, at[1] - rise(s)], n);
}

/// A phenomenon model: every view in `views` ([{yaw, pitch, age, a, b, acceleration}], picture
/// px) an extreme of three curves in three parts. Returns the model (its `gas` not yet set).
export function phenomenonModel(core, id, name, views) {
  const parts = [
    { id: `${id}-boundary-a`, name: 'Boundary A', curves: [`${id}-a`] },
    { id: `${id}-boundary-b`, name: 'Boundary B', curves: [`${id}-b`] },
    { id: `${id}-acceleration`, name: 'Acceleration', curves: [`${id}-acceleration`] },
  ];
  const extremes = views.map((v) => extreme(core, `${id}-y${v.yaw}-x${v.pitch}-a${v.age}`, [v.yaw, v.pitch, v.age], [
    { id: `${id}-a`, points: v.a, closed: false, colour: INK.a, width: 2, depth: 0 },
    { id: `${id}-b`, points: v.b, closed: false, colour: INK.b, width: 2, depth: 0 },
    { id: `${id}-acceleration`, points: v.acceleration, closed: false, colour: INK.acceleration, width: 2, depth: 0 },
  ], PAN));
  return { id, name, blend: 'linear', channels: GAS_CHANNELS, parts, extremes };
}

/// The saved `gas` of a phenomenon model made by phenomenonModel (every field written; the
/// rest of GasSpec's defaults where `spec` does not say).
export function gasSpec(id, spec) {
  return {
    boundaryA: `${id}-boundary-a`, boundaryB: `${id}-boundary-b`, acceleration: `${id}-acceleration`,
    emission: 'rate', rate: 20, count: 50, replaceFinished: true, startSeconds: 0, stopSeconds: -1,
    speed: 200, accelerationHeight: 100, depthScale: 1, speedDeviation: 0.2, orientationDeviation: 15,
    massDeviation: 0, massInfluence: 0, size: 1, alignToFlow: false, components: [], speedlines: [],
    speedlineShare: 0, afterPhysics: [], outlines: 'common', bucketDepth: 20, seed: '1',
    ...spec,
    seed: String(spec.seed ?? 1),  // text: 64 bits do not fit a JSON reader's double (as a tree's seed)
    physics: { enabled: false, gravity: 980, groundY: 0, bounce: 0.4, friction: 0.8, seconds: 1, ...(spec.physics ?? {}) },
  };
}
