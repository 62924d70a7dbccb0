// What the 3D section shows, without a page (docs/approximate-3d.md, "In the studio"): the
// transform's nine numbers with their labels, the transform a typed number makes, and the
// lines saying what the pen does now and what the model's objects hold.

/// The nine numbers of a transform, in the order the core takes them.
export const TRANSFORM_FIELDS = Object.freeze([
  { key: 'tx', label: 'x', title: 'Move right (model px)' },
  { key: 'ty', label: 'y', title: 'Move down (model px)' },
  { key: 'tz', label: 'z', title: 'Move away from the viewer (model px)' },
  { key: 'yaw', label: 'yaw °', title: 'Turn about the vertical axis (degrees)' },
  { key: 'pitch', label: 'pitch °', title: 'Tilt forward or back (degrees)' },
  { key: 'roll', label: 'roll °', title: 'Turn in the picture (degrees)' },
  { key: 'sx', label: 'scale x', title: 'Scale across' },
  { key: 'sy', label: 'scale y', title: 'Scale up and down' },
  { key: 'sz', label: 'scale z', title: 'Scale in depth' },
]);

export const SHAPES = Object.freeze([
  { value: 'auto', label: 'Auto', title: 'An ellipsoid when the outline is close to an ellipse, else inflated' },
  { value: 'ellipsoid', label: 'Ellipsoid', title: 'The ellipse fitted to the outline, as deep as it is narrow' },
  { value: 'inflated', label: 'Inflated', title: 'The outline inflated: wide areas fat, narrow ones thin' },
]);

/// `transform` (nine numbers) with field `index` set to the typed text, or null when the text
/// is no finite number (nothing is sent then).
export function typedTransform(transform, index, text) {
  if (!Array.isArray(transform) || transform.length !== 9 || index < 0 || index > 8) return null;
  const v = typeof text === 'number' ? text : Number(String(text).trim());
  if (String(text).trim() === '' || !Number.isFinite(v)) return null;
  const out = transform.slice();
  out[index] = v;
  return out;
}

/// The transform the section edits: the selected object's, else the whole model's.
export function transformShown(info) {
  if (!info) return null;
  const o = info.objects.find((x) => x.id === info.selectedObject);
  return o ? o.transform : info.modelTransform;
}

/// What the pen does in the 3D mode, for the status line.
export function modeHint(mode, info) {
  if (mode === 'object') {
    const o = info?.objects.find((x) => x.id === info.selectedObject);
    return o ? `Draw ${o.name}’s outline again with the pen: a closed round form.` : 'Draw a closed round form with the pen: it becomes a 3D object.';
  }
  if (mode === 'transform') return 'Drag the gizmo: its centre moves, its ring turns (Alt: in depth), its corner scales.';
  if (mode === 'paint') return 'Paint with the pen on the objects (the brush panel’s brush); only their silhouettes are shown.';
  return 'The pen draws curves.';
}

/// One line on the model's objects: counts, and why nothing is there yet.
export function approxSummary(info) {
  if (!info) return 'Select a model and edit one of its extremes.';
  if (!info.objects.length) return 'No 3D objects yet: New object, then draw a closed round form.';
  const n = info.objects.length, p = info.paint.length;
  const where = info.extreme ? (info.posed ? `posed in ${info.extreme}` : `at rest in ${info.extreme}`) : 'no extreme edited';
  return `${n} object${n === 1 ? '' : 's'}, ${p} paint stroke${p === 1 ? '' : 's'} (${info.particles} particles), ${info.silhouetteCurves} silhouette curve${info.silhouetteCurves === 1 ? '' : 's'}; ${where}`;
}
