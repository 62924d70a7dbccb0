// Keys as the timeline's rows show them: one diamond per frame for all the tracks of a row (a
// bone's row has its yaw, pitch and roll tracks, keyed together when the bone is posed).
const BONE_AXES = ['yaw', 'pitch', 'roll'];

/// The tracks a row shows: a bone row (property "bone:<id>") its three pose tracks, any other
/// row its property.
export function rowProperties({ property, bone }) {
  return bone ? BONE_AXES.map((a) => `bone:${bone}.${a}`) : [property];
}

/// The bone of a bone row's property "bone:<id>", '' for any other row.
export function boneOfRow(property) {
  return /^bone:[^.]+$/.test(property) ? property.slice(5) : '';
}

/// The keys of `object`'s tracks `properties` by frame: [{frame, keys: [{property, key}]}] in
/// frame order.
export function rowKeys(tl, object, properties) {
  const byFrame = new Map();
  for (const property of properties) {
    const track = tl.tracks.find((t) => t.object === object && t.property === property);
    for (const key of track?.keys ?? []) {
      if (!byFrame.has(key.frame)) byFrame.set(key.frame, []);
      byFrame.get(key.frame).push({ property, key });
    }
  }
  return [...byFrame.entries()].sort((a, b) => a[0] - b[0]).map(([frame, keys]) => ({ frame, keys }));
}

/// The keys of the chosen diamond {object, property, frame}: [{property, key}] (three for a
/// bone's pose key), [] when nothing is chosen or the keys are gone.
export function keysOfChoice(tl, choice) {
  if (!choice) return [];
  const bone = boneOfRow(choice.property);
  return rowKeys(tl, choice.object, rowProperties({ property: choice.property, bone }))
    .find((k) => k.frame === choice.frame)?.keys ?? [];
}

// The chosen diamond {object, property, frame} edited as one undoable edit: a bone's pose key
// through the studio's pose-key calls (all three tracks at once), any other row's single key.
// Each returns the core's result: {ok} or {ok: false, error}, nothing changed.

/// Moves the diamond to frame `to`.
export function moveDiamond(core, { object, property, frame }, to) {
  const bone = boneOfRow(property);
  return bone ? core.moveBoneKey(object, bone, frame, to) : core.moveKey(object, property, frame, to);
}

export function deleteDiamond(core, { object, property, frame }) {
  const bone = boneOfRow(property);
  return bone ? core.deleteBoneKey(object, bone, frame) : core.deleteKey(object, property, frame);
}

/// Sets the diamond's easing {interpolation, tension, continuity, bias}; a single key also
/// takes `value` (a pose key's three values are the Bone pose fields').
export function easeDiamond(core, { object, property, frame }, { value, interpolation, tension, continuity, bias }) {
  const bone = boneOfRow(property);
  if (bone) return core.setBoneKeyInterpolation(object, bone, frame, interpolation, tension, continuity, bias);
  return core.setKey(object, property, frame, value, interpolation, tension, continuity, bias);
}
