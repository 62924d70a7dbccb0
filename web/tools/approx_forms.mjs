// The geometry of the approximate-3D examples (make_approx_examples.mjs), worked out
// analytically so the files need no mesh: every object is drawn as an ellipse, which Auto builds
// into an ellipsoid (its depth semi-axis the smaller semi-axis times `depth`); a pose maps it to
// the view as approx_spec.hpp's ApproxPose says; the orthographic outline of a posed ellipsoid
// is an ellipse, and a ray along +z meets it where a quadratic says.
// Frame: the scene's (x right, y down, z away from the viewer), angles in degrees; matrices are
// arrays of rows.
const rad = (d) => (d * Math.PI) / 180;

const mul = (A, B) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
const apply = (A, v) => A.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
const diag = ([a, b, c]) => [[a, 0, 0], [0, b, 0], [0, 0, c]];
const add = (a, b) => a.map((v, i) => v + b[i]);
const sub = (a, b) => a.map((v, i) => v - b[i]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
const transpose = (A) => [0, 1, 2].map((i) => A.map((row) => row[i]));
const det = (A) => dot(A[0], cross(A[1], A[2]));
function inverse(A) {
  const d = det(A), [r0, r1, r2] = A;
  // The adjugate's columns are the cross products of the rows.
  return transpose([cross(r1, r2), cross(r2, r0), cross(r0, r1)]).map((row) => row.map((v) => v / d));
}

// core/anim/rotation.hpp: rotateY takes +z towards +x, rotateX +y towards +z, rotateZ +x towards +y.
const rotateY = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[c, 0, s], [0, 1, 0], [-s, 0, c]]; };
const rotateX = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[1, 0, 0], [0, c, -s], [0, s, c]]; };
const rotateZ = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[c, -s, 0], [s, c, 0], [0, 0, 1]]; };
/// rotationOf: yaw, then pitch about the turned x axis, then roll about the turned view axis.
export const rotationOf = ([yaw, pitch, roll]) => mul(mul(rotateY(yaw), rotateX(pitch)), rotateZ(roll));

/// A Transform3 of the file: {translate, rotate: [yaw, pitch, roll], scale}.
export const transform = ({ translate = [0, 0, 0], rotate = [0, 0, 0], scale = [1, 1, 1] } = {}) => ({ translate, rotate, scale });

/// An object drawn as an ellipse: centre [x, y] (model px at rest), semi-axes a (along `angle`
/// degrees from +x, y down) and b, `depth` the share of b its depth semi-axis is.
export function ellipseForm({ centre, a, b, angle = 0, depth = 1 }) {
  const c = Math.cos(rad(angle)), s = Math.sin(rad(angle)), d = b * depth;
  // Columns: the three semi-axes as vectors.
  const E = [[a * c, -b * s, 0], [a * s, b * c, 0], [0, 0, d]];
  return { centre: [centre[0], centre[1], 0], E, a, b, angle, depth };
}

/// The rest outline of a form as a pen would draw it: `n` points round the ellipse, wobbled by
/// a few slow waves (a share `wobble` of b, well inside kEllipseTolerance), starting at its top.
export function restOutline(form, { n = 72, wobble = 0.02, phase = 0 } = {}) {
  const pts = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const w = 1 + wobble * (0.6 * Math.sin(3 * t + phase) + 0.4 * Math.sin(5 * t + 2 * phase));
    const p = add(form.centre, apply(form.E, [w * Math.cos(t), w * Math.sin(t), 0]));
    pts.push([p[0], p[1]]);
  }
  return startAtTop(pts);
}

/// Rotates a closed loop of points to start at its topmost one and run clockwise on the screen
/// (y down), so that every extreme's copy of an outline starts and turns alike.
export function startAtTop(points) {
  let area = 0;
  points.forEach(([x, y], i) => { const [u, v] = points[(i + 1) % points.length]; area += x * v - u * y; });
  const pts = area < 0 ? [...points].reverse() : points;
  let top = 0;
  pts.forEach((p, i) => { if (p[1] < pts[top][1]) top = i; });
  return [...pts.slice(top), ...pts.slice(0, top)];
}

/// ApproxPose's map of one object to the view: view = L p + offset.
///   view(p) = pivot + M.t + M.R M.S (O(p) - pivot),  O(p) = c + O.t + O.R O.S (p - c).
export function objectToView(model, object, centre, pivot) {
  const M = mul(rotationOf(model.rotate), diag(model.scale));
  const O = mul(rotationOf(object.rotate), diag(object.scale));
  const L = mul(M, O);
  const placed = apply(M, sub(add(centre, object.translate), pivot));
  const offset = sub(add(add(pivot, model.translate), placed), apply(L, centre));
  return { L, offset, point: (p) => add(apply(L, p), offset) };
}

/// A form posed: its unit-sphere map to the view (q = A u + o) and what follows from it.
export function posed(form, map) {
  const A = mul(map.L, form.E), o = map.point(form.centre), Ainv = inverse(A);
  const scale = Math.cbrt(Math.abs(det(map.L)));
  // The turn of the object's own x axis in the picture (the paint's angles are relative to it).
  const xAxis = apply(map.L, [1, 0, 0]);
  return { form, map, A, Ainv, o, scale, turn: Math.atan2(xAxis[1], xAxis[0]), depth: o[2] };
}

/// The orthographic outline of a posed form: the great circle of the unit sphere whose view
/// normal is edge-on (u . A^-1 e_z = 0), mapped to the view; `n` points from the top, clockwise.
export function outline(p, n = 72) {
  const g = unit([p.Ainv[0][2], p.Ainv[1][2], p.Ainv[2][2]]);
  const helper = Math.abs(g[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const e1 = unit(cross(g, helper)), e2 = cross(g, e1);
  const pts = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const q = add(p.o, apply(p.A, add(e1.map((v) => v * Math.cos(t)), e2.map((v) => v * Math.sin(t)))));
    pts.push([q[0], q[1]]);
  }
  return startAtTop(pts);
}

/// Where the ray along +z through the view point (x, y) first meets a posed form: {t (view z),
/// u (unit-sphere point)}, or null when it misses.
export function hit(p, x, y) {
  // u(t) = Ainv ((x, y, t) - o) = u0 + t k; |u|^2 = 1.
  const u0 = apply(p.Ainv, [x - p.o[0], y - p.o[1], -p.o[2]]);
  const k = [p.Ainv[0][2], p.Ainv[1][2], p.Ainv[2][2]];
  const a = dot(k, k), b = 2 * dot(u0, k), c = dot(u0, u0) - 1, disc = b * b - 4 * a * c;
  if (disc < 0) return null;
  const t = (-b - Math.sqrt(disc)) / (2 * a);
  return { t, u: add(u0, k.map((v) => v * t)) };
}

/// The surface point and outward normal (object space) of a form at unit-sphere point u.
export function surfaceAt(form, u) {
  const position = add(form.centre, apply(form.E, u));
  const normal = unit(apply(transpose(inverse(form.E)), u));
  return { position, normal };
}

/// The view normal's z of an object-space normal under a pose (< 0: faces the viewer).
export function viewNormalZ(p, normal) {
  return unit(apply(transpose(inverse(p.map.L)), normal))[2];
}

/// The point of a form's surface facing the viewer at rest, straight in front of (x, y) on its
/// outline's plane: where a small part sits on a bigger one (an eye on the head).
export function frontAt(form, x, y) {
  const rest = posed(form, { L: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], point: (q) => q });
  const h = hit(rest, x, y);
  return h ? surfaceAt(form, h.u) : null;
}
