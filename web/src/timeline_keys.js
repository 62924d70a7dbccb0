// Keys as the timeline's rows show them: one diamond per frame for all the tracks of a row (a
// bone's row has its yaw, pitch and roll tracks, keyed together when the bone is posed).
const BONE_AXES = ['yaw', 'pitch', 'roll'];

/// The tracks a row shows: a bone row (property "bone:<id>") its three pose tracks, any other
/// row its property.
export function rowProperties({ property, bone }) {
  return bone ? BONE_AXES.map((a) => `bone:${bone}.${a}`) : [property];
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
  const bone = /^bone:[^.]+$/.test(choice.property) ? choice.property.slice(5) : '';
  return rowKeys(tl, choice.object, rowProperties({ property: choice.property, bone }))
    .find((k) => k.frame === choice.frame)?.keys ?? [];
}

/// Moves the keys of one diamond {frame, keys} to frame `to`, all or none (refused when one of
/// the tracks has a key there already).
export function moveKeys(core, object, { frame, keys }, to) {
  const moved = [];
  for (const { property } of keys) {
    if (!core.moveKey(object, property, frame, to)) break;
    moved.push(property);
  }
  if (moved.length === keys.length) return true;
  for (const property of moved) core.moveKey(object, property, to, frame);
  return false;
}
