// The outline of a solid seen from one side, for the example generators: a solid made of convex
// pieces (each given by 3D points, e.g. an ellipsoid's surface) projects to the union of their
// convex hulls; the union's outline, with the joins between pieces rounded a little (as a
// draughtsman blends a jaw into a skull), is traced from a signed distance field by marching
// squares. Points are [x, y] picture px.
import { rad } from './model_drawing.mjs';

/// Convex hull of 2D points (monotone chain), counter-clockwise with y up (clockwise on screen).
export function hull(points) {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list) => {
    const h = [];
    for (const q of list) {
      while (h.length >= 2 && cross(h.at(-2), h.at(-1), q) <= 0) h.pop();
      h.push(q);
    }
    return h.slice(0, -1);
  };
  return [...half(p), ...half([...p].reverse())];
}

/// Signed distance from `p` to a convex polygon (negative inside).
export function polygonDistance(poly, [x, y]) {
  let best = Infinity, inside = true;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i], [bx, by] = poly[(i + 1) % poly.length];
    const ex = bx - ax, ey = by - ay, wx = x - ax, wy = y - ay;
    const t = Math.max(0, Math.min(1, (wx * ex + wy * ey) / (ex * ex + ey * ey || 1)));
    best = Math.min(best, Math.hypot(wx - ex * t, wy - ey * t));
    if (ex * wy - ey * wx < 0) inside = false;
  }
  return inside ? -best : best;
}

/// Smooth minimum: the union of two distance fields, with joins rounded over about `k` px.
const smin = (a, b, k) => {
  if (k <= 0) return Math.min(a, b);
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - (h * h * k) / 4;
};

/// The field of the union of `polygons` (each a hull, as `hull` gives it: counter-clockwise
/// with y up is clockwise on screen, which polygonDistance's inside test expects).
export function unionField(polygons, round = 8) {
  return (p) => polygons.reduce((d, poly) => smin(d, polygonDistance(poly, p), round), Infinity);
}

/// The longest closed outline where `field` crosses 0, traced on a `step` px grid over `box`
/// [x0, y0, x1, y1]: [[x, y]], in either direction (startAt orients it).
export function outline(field, box, step = 1.5) {
  const [x0, y0] = [box[0] - 4 * step, box[1] - 4 * step];
  const nx = Math.ceil((box[2] - box[0]) / step) + 9, ny = Math.ceil((box[3] - box[1]) / step) + 9;
  const v = new Float64Array(nx * ny);
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) v[j * nx + i] = field([x0 + i * step, y0 + j * step]);
  const at = (i, j) => v[j * nx + i];
  // Crossing points on grid edges, keyed by edge: 'h,i,j' between (i,j)-(i+1,j), 'v,i,j' between (i,j)-(i,j+1).
  const point = (key) => {
    const [kind, i, j] = key.split(',');
    const [a, b] = kind === 'h' ? [at(+i, +j), at(+i + 1, +j)] : [at(+i, +j), at(+i, +j + 1)];
    const t = a / (a - b);
    return kind === 'h' ? [x0 + (+i + t) * step, y0 + +j * step] : [x0 + +i * step, y0 + (+j + t) * step];
  };
  const next = new Map();
  for (let j = 0; j + 1 < ny; j++) for (let i = 0; i + 1 < nx; i++) {
    // Corners a (i,j), b (i+1,j), c (i+1,j+1), d (i,j+1); edges top, right, bottom, left.
    const inA = at(i, j) < 0, inB = at(i + 1, j) < 0, inC = at(i + 1, j + 1) < 0, inD = at(i, j + 1) < 0;
    const top = `h,${i},${j}`, right = `v,${i + 1},${j}`, bottom = `h,${i},${j + 1}`, left = `v,${i},${j}`;
    // Each segment runs with the inside on its left as seen on the screen (loops run counter-clockwise).
    const seg = (from, to) => next.set(from, to);
    const code = (inA ? 1 : 0) | (inB ? 2 : 0) | (inC ? 4 : 0) | (inD ? 8 : 0);
    switch (code) {
      case 1: seg(left, top); break;
      case 2: seg(top, right); break;
      case 3: seg(left, right); break;
      case 4: seg(right, bottom); break;
      case 5: seg(left, top); seg(right, bottom); break;
      case 6: seg(top, bottom); break;
      case 7: seg(left, bottom); break;
      case 8: seg(bottom, left); break;
      case 9: seg(bottom, top); break;
      case 10: seg(top, right); seg(bottom, left); break;
      case 11: seg(bottom, right); break;
      case 12: seg(right, left); break;
      case 13: seg(right, top); break;
      case 14: seg(top, left); break;
      default: break;
    }
  }
  const loops = [];
  const seen = new Set();
  for (const start of next.keys()) {
    if (seen.has(start)) continue;
    const loop = [];
    for (let k = start; k !== undefined && !seen.has(k); k = next.get(k)) {
      seen.add(k);
      loop.push(point(k));
    }
    loops.push(loop);
  }
  return loops.reduce((a, b) => (b.length > a.length ? b : a), []);
}

/// `loop` turned to start at its point nearest `near` and to run clockwise on screen, or
/// counter-clockwise with `ccw`; thinned to points at least `spacing` px apart.
export function startAt(loop, near, { ccw = false, spacing = 2 } = {}) {
  let area = 0;
  loop.forEach(([x, y], i) => { const [u, w] = loop[(i + 1) % loop.length]; area += x * w - u * y; });
  let pts = (area > 0) === !ccw ? loop : [...loop].reverse();  // area > 0: clockwise on screen (y down)
  let k = 0;
  pts.forEach((p, i) => { if (Math.hypot(p[0] - near[0], p[1] - near[1]) < Math.hypot(pts[k][0] - near[0], pts[k][1] - near[1])) k = i; });
  pts = [...pts.slice(k), ...pts.slice(0, k)];
  const out = [pts[0]];
  for (const p of pts) if (Math.hypot(p[0] - out.at(-1)[0], p[1] - out.at(-1)[1]) >= spacing) out.push(p);
  return out;
}

/// Points of an ellipsoid's surface: centre c, half-axes along x, y, z (model axes).
export function ellipsoid(c, [rx, ry, rz], n = 28) {
  const out = [];
  for (let i = 0; i <= n / 2; i++) {
    const phi = (Math.PI * i) / (n / 2) - Math.PI / 2;
    for (let j = 0; j < n; j++) {
      const th = (2 * Math.PI * j) / n;
      out.push([c[0] + rx * Math.cos(phi) * Math.cos(th), c[1] + ry * Math.sin(phi), c[2] + rz * Math.cos(phi) * Math.sin(th)]);
    }
  }
  return out;
}

/// Where an orthographic ray through picture point (X, Y) (relative to CENTRE), turned by
/// `yaw`, enters an ellipsoid, as the depth t along the view axis (Infinity if it misses); with
/// `inside`, where it first meets a point of it that passes that test (1 px steps).
export function rayEntry(yaw, X, Y, { c, r }, inside) {
  const cy = Math.cos(rad(yaw)), sy = Math.sin(rad(yaw));
  const o = [X * cy, Y, -X * sy], d = [sy, 0, cy];  // model point on the ray: o + t d
  let A = 0, B = 0, C = -1;
  for (let k = 0; k < 3; k++) {
    const u = (o[k] - c[k]) / r[k], w = d[k] / r[k];
    A += w * w; B += 2 * u * w; C += u * u;
  }
  const disc = B * B - 4 * A * C;
  if (disc < 0) return Infinity;
  const t0 = (-B - Math.sqrt(disc)) / (2 * A), t1 = (-B + Math.sqrt(disc)) / (2 * A);
  if (!inside) return t0;
  for (let t = t0; t <= t1; t += 1) if (inside(o.map((v, k) => v + t * d[k]))) return t;
  return Infinity;
}

/// Pulls points that lie outside the outline (or within `margin` of it) just inside it, as a
/// feature on the far side of the face is drawn against the contour, not past it.
export function keepInside(points, field, margin = 4) {
  return points.map((p) => {
    let q = [p[0], p[1]];
    for (let k = 0; k < 6; k++) {
      const d = field(q);
      if (d <= -margin) break;
      const gx = (field([q[0] + 0.5, q[1]]) - field([q[0] - 0.5, q[1]])), gy = (field([q[0], q[1] + 0.5]) - field([q[0], q[1] - 0.5]));
      const g = Math.hypot(gx, gy) || 1;
      q = [q[0] - ((d + margin) * gx) / g, q[1] - ((d + margin) * gy) / g];
    }
    return q;
  });
}
