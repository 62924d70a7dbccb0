// Paint of the approximate-3D examples as the studio lays it (Listing 5.1, top): gestures drawn
// in one extreme's view become dabs along them, each dab cast along the view onto the posed
// objects and kept as a particle in the object's own space (position, normal, radius over the
// map's scale, opacity, angle relative to the object's turned x axis). The core's PaintViews
// then places the same particles in every extreme. Numbers rounded to keep the files small.
import { hit, surfaceAt } from './approx_forms.mjs';

const r1 = (v) => Math.round(v * 10) / 10, r2 = (v) => Math.round(v * 100) / 100, r3 = (v) => Math.round(v * 1000) / 1000;
const rgb = (hex) => [1, 3, 5].map((i) => Math.round((parseInt(hex.slice(i, i + 2), 16) / 255) * 10000) / 10000);

/// A brush style of the file (as a model curve's): a round paint tip in `colour` at `alpha`.
export function paintStyle(colour, { alpha = 1, width = 6, softness = 0.35, kind = 'air', seed = 1 } = {}) {
  return {
    color: [...rgb(colour), alpha], fill: null,
    pressure: { enabled: false, minWidth: width, maxWidth: width, gamma: 1, drivesOpacity: false, minOpacity: 0.2 },
    brush: { kind, softness, spacing: 0.25, flowRate: 20, jitter: 0, seed },
  };
}

/// Empty particle arrays of the file's paint stroke.
const emptyParticles = () => ({ object: [], position: [], normal: [], radius: [], opacity: [], angle: [] });

/// Adds one particle (object index `object`, object-space position and normal) to `out`.
export function pushParticle(out, { object, position, normal, radius, opacity = 1, angle = 0 }) {
  out.object.push(object);
  out.position.push(...position.map(r1));
  out.normal.push(...normal.map(r3));
  out.radius.push(r2(radius));
  out.opacity.push(r2(opacity));
  out.angle.push(r2(angle));
}

/// Dabs every `step` px along a polyline of view points, each turned along the line.
function dabsAlong(line, step) {
  const out = [];
  for (let i = 0; i + 1 < line.length; i++) {
    const [a, b] = [line[i], line[i + 1]];
    const length = Math.hypot(b[0] - a[0], b[1] - a[1]), n = Math.max(1, Math.round(length / step));
    const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
    for (let k = 0; k < n; k++) out.push({ x: a[0] + ((b[0] - a[0]) * k) / n, y: a[1] + ((b[1] - a[1]) * k) / n, angle });
  }
  if (line.length) out.push({ x: line.at(-1)[0], y: line.at(-1)[1], angle: out.at(-1)?.angle ?? 0 });
  return out;
}

/// One paint stroke painted in a view: `gestures` (polylines of view points, each dab's radius
/// and opacity given by `radius(i, k)`/`opacity(i, k)` for gesture i, dab k, or numbers) cast onto
/// `targets` ([{index, posed}]: the objects the dabs may land on, nearest hit wins). Dabs that
/// miss every target are left out (the studio would tie them to the nearest rim). Returns the
/// file's paint stroke and how many dabs missed.
export function paintInView({ id, primitive, style, targets, gestures, radius = 3, opacity = 1, step }) {
  const particles = emptyParticles();
  let missed = 0;
  const value = (f, i, k) => (typeof f === 'function' ? f(i, k) : f);
  gestures.forEach((line, i) => {
    const spacing = step ?? Math.max(1, value(radius, i, 0) * 0.9);
    dabsAlong(line, spacing).forEach((d, k) => {
      let best = null;
      for (const t of targets) {
        const h = hit(t.posed, d.x, d.y);
        if (h && (!best || h.t < best.h.t)) best = { h, t };
      }
      if (!best) { missed++; return; }
      const { position, normal } = surfaceAt(best.t.posed.form, best.h.u);
      pushParticle(particles, { object: best.t.index, position, normal, radius: value(radius, i, k) / best.t.posed.scale,
        opacity: value(opacity, i, k), angle: d.angle - best.t.posed.turn });
    });
  });
  return { stroke: { id, primitive, style, particles }, missed };
}

/// A paint stroke whose particles are placed straight on an object's surface (object space):
/// `points` [{position, normal, radius, opacity, angle}].
export function paintOnSurface({ id, primitive, style, object, points }) {
  const particles = emptyParticles();
  for (const p of points) pushParticle(particles, { object, ...p });
  return { id, primitive, style, particles };
}

/// A small seeded random generator (mulberry32), so the examples regenerate the same.
export function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
