// Pure helpers of the Skeleton section: bone depths for the tree, the readable text of an
// order override, the bones a binding may share its points with, and the blend zone's knots.
// No DOM, so node tests read them as specifications.

/// Depth of each bone in the hierarchy (roots 0); bones come parents-first from the core.
export function boneDepths(bones) {
  const depth = new Map();
  for (const b of bones) depth.set(b.id, b.parentId && depth.has(b.parentId) ? depth.get(b.parentId) + 1 : 0);
  return depth;
}

/// The bones a binding to `boneId` may share its points with: its parent and its children.
export function secondBoneChoices(bones, boneId) {
  const bone = bones.find((b) => b.id === boneId);
  if (!bone) return [];
  return bones.filter((b) => b.id === bone.parentId || b.parentId === boneId);
}

/// A blend zone "from..to along the bone" (0 = head, 1 = tail) as weight knots: the bone holds
/// the points fully up to `from`, the second bone fully from `to`, linear between. null when
/// the zone is not 0 <= from < to <= 1.
export function blendKnots(from, to) {
  const a = Number(from), b = Number(to);
  if (!Number.isFinite(a) || !Number.isFinite(b) || a < 0 || b > 1 || a >= b) return null;
  return [[a, 1, 0], [b, 0, 1]];
}

/// The blend zone shown for a binding's knots: where the bone starts letting go and where the
/// second bone holds fully (the first and last knots); the defaults for a rigid binding.
export function blendZone(weights) {
  if (!weights?.length) return { from: 0.8, to: 1 };
  return { from: weights[0][0], to: weights.at(-1)[0] };
}

const num = (v) => String(+Number(v).toFixed(1));

/// "Arm in front of Torso, frames 10-20", "Arm in front of Torso while Y rotation 30-60",
/// "Order of extreme e3 while nearest". `names` maps part and channel ids to names.
export function overrideText(o, names = {}) {
  const name = (id) => names[id] ?? id;
  if (o.kind === 'extremeOrder') return `Order of extreme ${o.extremeId} while nearest`;
  const range = o.rangeChannel ? ` while ${name(o.rangeChannel)} ${num(o.from)}-${num(o.to)}`
    : `, frames ${num(o.from)}-${num(o.to)}`;
  return `${name(o.frontPart)} in front of ${name(o.backPart)}${range}`;
}

/// The numbers of `fields` ({key: text}) or the name of the first one that is not a number.
export function readNumbers(fields) {
  const out = {};
  for (const [k, text] of Object.entries(fields)) {
    const v = String(text).trim() === '' ? NaN : Number(text);
    if (!Number.isFinite(v)) return { bad: k };
    out[k] = v;
  }
  return { values: out };
}
