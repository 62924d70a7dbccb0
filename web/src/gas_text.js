// What the Gas section shows, without a page (docs/gas.md, "In the studio"): which phenomenon
// the panel is about, the settings' inputs grouped as the panel lays them out with their
// labels, the models a phenomenon may draw its particles with, the settings patch one input
// or tick makes (the file's "gas" field names, so the core checks it as it checks a file),
// and the lines saying what the phenomenon does now.

/// The number inputs, in the panel's groups: the file's field (within "physics" when
/// `physics`), its label and what it means (the range comes from the core's gasRules()).
export const GAS_GROUPS = Object.freeze([
  { title: 'Particles', fields: [
    { field: 'rate', label: 'rate /s', title: 'Particles emitted per second (emission: rate)' },
    { field: 'count', label: 'count', title: 'Particles kept alive (emission: count)' },
    { field: 'startSeconds', label: 'start s', title: 'When emission starts, seconds of the timeline (negative: already under way at frame 0)' },
    { field: 'stopSeconds', label: 'stop s', title: 'When emission stops, seconds of the timeline (-1: never)' },
  ] },
  { title: 'Motion', fields: [
    { field: 'speed', label: 'speed px/s', title: 'Speed along the path where the acceleration curve is at its start height' },
    { field: 'accelerationHeight', label: 'curve px', title: 'The acceleration curve this far above its first point doubles the speed' },
    { field: 'depthScale', label: 'depth', title: 'The inflated volume’s depth, as a share of the path’s half width' },
    { field: 'speedDeviation', label: '± speed', title: 'Each particle’s speed varies by up to this share' },
    { field: 'orientationDeviation', label: '± turn °', title: 'Each particle’s component turns (roll, yaw, pitch) by up to this many degrees' },
    { field: 'massDeviation', label: '± mass', title: 'Each particle’s mass varies about 1 by up to this share' },
    { field: 'massInfluence', label: 'mass px/s²', title: 'How far a particle one mass off the mean drifts down (heavier) or up' },
  ] },
  { title: 'Drawing', fields: [
    { field: 'size', label: 'size', title: 'Components are drawn at this scale of their drawing' },
    { field: 'speedlineShare', label: 'speedlines', title: 'Share of particles drawn as speedlines, on top of the others' },
    { field: 'bucketDepth', label: 'bucket px', title: 'Depth range sorted together; with common outlines, particles in one bucket share one outline' },
  ] },
  { title: 'Physics', fields: [
    { field: 'gravity', physics: true, label: 'gravity px/s²', title: 'Pulls along the drawing’s +y (down)' },
    { field: 'groundY', physics: true, label: 'ground y', title: 'The ground line particles bounce on, model px (the drawing’s y)' },
    { field: 'bounce', physics: true, label: 'bounce', title: 'Share of the vertical speed kept at a bounce' },
    { field: 'friction', physics: true, label: 'friction', title: 'Share of the horizontal speed kept at a bounce' },
    { field: 'seconds', physics: true, label: 'time s', title: 'How long a particle lives after it leaves its path' },
  ] },
]);

/// The three lists of components a model may be ticked in.
export const GAS_LISTS = Object.freeze([
  { list: 'components', label: 'particle', title: 'Its particles are drawn with this model (each keeps one for its life)' },
  { list: 'speedlines', label: 'speedline', title: 'Speedline particles are drawn with this model, on top of the others' },
  { list: 'afterPhysics', label: 'after physics', title: 'When physics takes a particle over it is drawn with this model (foam)' },
]);

/// The phenomenon the panel shows: the selected model when it is one, else the timeline
/// instance's model when that is one; with its instance (the timeline's when of this
/// phenomenon, else its first, '' when none). `models`: [{id, gas}], `instances`: [{id, modelId}].
export function gasInView(models, instances, selectedModel, timelineInstance) {
  const isGas = (id) => models.some((m) => m.id === id && m.gas);
  const shown = instances.find((i) => i.id === timelineInstance);
  const modelId = isGas(selectedModel) ? selectedModel : shown && isGas(shown.modelId) ? shown.modelId : '';
  if (!modelId) return null;
  const instance = shown?.modelId === modelId ? shown : instances.find((i) => i.modelId === modelId);
  return { modelId, instanceId: instance?.id ?? '' };
}

/// The models a phenomenon may draw with: every model that is neither a phenomenon nor a tree,
/// nor the phenomenon itself, in the project's order.
export function componentChoices(models, phenomenonId) {
  return models.filter((m) => m.id !== phenomenonId && !m.gas && !m.tree);
}

/// The settings patch setting a number: {rate: 30} or {physics: {bounce: 0.5}}.
export function numberPatch(field, physics, value) {
  return physics ? { physics: { [field]: value } } : { [field]: value };
}

/// The settings patch ticking (or unticking) model `id` in list `list` of `settings`.
export function tickPatch(settings, list, id, on) {
  const now = settings[list] ?? [];
  const next = on ? (now.includes(id) ? now : [...now, id]) : now.filter((x) => x !== id);
  return { [list]: next };
}

/// A number as typed: the number, or null when it is not one (empty, text, NaN, Infinity).
export function typedNumber(text) {
  const t = String(text).trim();
  if (t === '') return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/// The line under the phenomenon's name: its particles now, or why it draws nothing.
export function gasStatusText(info) {
  if (!info) return '';
  const at = `${+info.seconds.toFixed(2)} s`;
  if (info.problem) return `Draws nothing yet: ${info.problem}.`;
  const cut = info.alive > info.particles ? ` (${info.alive} alive, cut at the bound)` : '';
  return `${info.particles} particle${info.particles === 1 ? '' : 's'} at ${at}${cut}.`;
}

/// What the pen does after Draw on a path part.
export function drawHint(role) {
  if (role === 'acceleration') {
    return 'Draw the acceleration curve left to right: its length is the way along the path, its height above its start the speed (higher is faster).';
  }
  return `Draw ${role === 'boundaryA' ? 'Boundary A' : 'Boundary B'} with the pen, from where the particles start in the direction they travel (e.g. up from the chimney).`;
}
