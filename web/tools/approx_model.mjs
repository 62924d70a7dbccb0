// An approximate 3D model of the examples as an animator builds one in the studio (dissertation
// 5.3.1-5.3.2): each object's source drawn once with the pen as a closed ellipse at rest, each
// extreme's pose of the model and objects, and each extreme's inked outlines: the posed objects'
// silhouettes, drawn with the pen back to front and filled, one curve per object recorded in
// `silhouettes` (so every extreme's copy is the same curve and the in-betweens match them).
import { drawStrokes } from './model_drawing.mjs';
import { ellipseForm, objectToView, outline, posed, restOutline, transform } from './approx_forms.mjs';

const round = (v) => Math.round(v * 1000) / 1000;
const roundT = (t) => ({ translate: t.translate.map(round), rotate: t.rotate.map(round), scale: t.scale.map(round) });

/// `objects`: [{id, name, form: ellipseForm args, depth, colour, fill, fillAlpha, width, curve
/// (the outline's curve id; default the object id), place: Transform3 args at rest (where it
/// sits on the others), inked (false: no outline curve)}]; `extremes`: [{id, coords, model:
/// Transform3 args, objects: {objectId: Transform3 args} (instead of its `place`), order:
/// {objectId: depth bias px}}]; `pivot` [x, y, z]. Returns {model, approx, posedIn(extremeId)}.
export function approxModel(core, { id, name, channels, pivot, objects, extremes }) {
  const forms = objects.map((o) => ellipseForm({ ...o.form }));
  const curveOf = (o) => o.curve ?? o.id;
  // The sources: each ellipse drawn once with the pen, hand-wobbled (its own phase), at rest.
  const sources = drawStrokes(core, objects.map((o, i) => ({ id: `src-${o.id}`, points: restOutline(forms[i], { phase: 1.3 * i }),
    closed: true, colour: '#4a90d9', width: 2 })), [0, 0], 5);
  const transformsOf = (e) => objects.map((o) => transform(e.objects?.[o.id] ?? o.place ?? {}));
  const posedIn = new Map(extremes.map((e) => {
    const model = transform(e.model), ts = transformsOf(e);
    return [e.id, forms.map((f, i) => posed(f, objectToView(model, ts[i], f.centre, pivot)))];
  }));

  const modelExtremes = extremes.map((e) => {
    const shown = objects.map((o, i) => ({ o, p: posedIn.get(e.id)[i] })).filter(({ o }) => o.inked !== false);
    // A sparser pen than the default keeps the files small (outlines are smooth).
    const drawn = drawStrokes(core, shown.map(({ o, p }) => ({ id: curveOf(o), points: outline(p, o.samples ?? 72), closed: true,
      colour: o.colour, fill: o.fill, fillAlpha: o.fillAlpha, width: o.width ?? 3 })), [0, 0], 5);
    // Back to front by the centre's depth (z away from the viewer), with the extreme's biases.
    const entries = shown.map(({ o, p }, i) => ({ depth: p.depth + (e.order?.[o.id] ?? 0), stroke: { ...drawn[i], id: curveOf(o) } }));
    entries.sort((a, b) => b.depth - a.depth);
    return { id: e.id, coords: e.coords, curves: entries.map((x) => x.stroke) };
  });

  const inked = objects.filter((o) => o.inked !== false);
  const model = { id, name, blend: 'linear', channels, extremes: modelExtremes,
    parts: inked.map((o) => ({ id: `part-${o.id}`, name: o.name, curves: [curveOf(o)] })) };
  const approx = {
    pivot: pivot.map(round),
    objects: objects.map((o, i) => ({ id: o.id, name: o.name, shape: 'auto', depth: o.form.depth ?? 1, source: { ...sources[i], id: `src-${o.id}` } })),
    poses: extremes.map((e) => ({ extreme: e.id, model: roundT(transform(e.model)), objects: transformsOf(e).map(roundT) })),
    paint: [],
    silhouettes: inked.map((o) => ({ object: o.id, rank: 0, curve: curveOf(o) })),
  };
  const indexOf = (objectId) => objects.findIndex((o) => o.id === objectId);
  /// The objects posed in an extreme as paint targets: [{index, posed}] of the named ones.
  const targets = (extremeId, ids) => ids.map((oid) => ({ index: indexOf(oid), posed: posedIn.get(extremeId)[indexOf(oid)] }));
  /// A point of an object's rest ellipse, u along its long axis and v across (in semi-axes),
  /// where an extreme shows it: gestures laid out on the drawn form land on its front.
  const onForm = (extremeId, objectId) => {
    const i = indexOf(objectId), f = forms[i], p = posedIn.get(extremeId)[i].map.point;
    return (u, v) => p([0, 1, 2].map((k) => f.centre[k] + u * f.E[k][0] + v * f.E[k][1])).slice(0, 2);
  };
  return { model, approx, forms, posedIn: (e) => posedIn.get(e), targets, indexOf, onForm };
}
