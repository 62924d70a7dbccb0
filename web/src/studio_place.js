// Where the animator was in the project, kept for this tab across a reload (sessionStorage):
// the model selected and where its sliders stood, the frame, and whether the camera view was
// on. The autosave keeps the project; this keeps the place in it, so a reload or a crashed tab
// comes back to the same model and pose rather than to the sketch layer. A new tab starts from
// the sketch layer, as a project opened afresh does.
const KEY = 'inkbetween.place';

/// The place the panels' state shows (studio_state.js): {model, channels: {channel id: value},
/// frame, cameraView}.
export function placeOf(state) {
  const sliders = state.selection?.sliders;
  const model = sliders?.model ?? '';
  const channels = {};
  const ids = (state.document?.models?.find((m) => m.id === model)?.channels ?? []).map((c) => c.id);
  ids.forEach((id, i) => { if (Number.isFinite(sliders.coords?.[i])) channels[id] = sliders.coords[i]; });
  return { model, channels, frame: state.playhead?.frame ?? 0, cameraView: state.playhead?.cameraView === true };
}

/// The place kept for this tab, or null (none, or not one this page wrote).
export function readPlace(storage = globalThis.sessionStorage) {
  try {
    const v = JSON.parse(storage.getItem(KEY) ?? 'null');
    if (!v || typeof v !== 'object' || typeof v.model !== 'string') return null;
    const channels = {};
    for (const [id, value] of Object.entries(v.channels ?? {})) if (Number.isFinite(value)) channels[id] = value;
    return { model: v.model, channels, frame: Number.isFinite(v.frame) ? v.frame : 0, cameraView: v.cameraView === true };
  } catch { return null; }
}

export function writePlace(place, storage = globalThis.sessionStorage) {
  try { storage.setItem(KEY, JSON.stringify(place)); } catch { /* storage full or refused: the place is a convenience */ }
}

/// Goes back to `place` in the project just restored; each step only where the project still has
/// what it names (a model deleted, or the autosave a step behind, leaves that step out).
export function returnTo(place, core) {
  if (!place) return;
  if (place.model && core.modelInfo(place.model) && core.selectModel(place.model).ok) {
    for (const [id, value] of Object.entries(place.channels)) core.setChannel(id, value);
  }
  if (place.frame > 0) core.goToFrame(place.frame);
  if (place.cameraView) core.setCameraView(true);
}

/// Keeps the place up to date after every frame that moved the selection or the playhead (not
/// during playback: the frame it stops on is kept).
export class PlaceKeeper {
  constructor(storage = globalThis.sessionStorage) {
    this.storage = storage;
    this.text = null;
  }

  bind(studio) {
    studio.onFrame((state, changed) => {
      if (!changed.has('selection') && !changed.has('playhead')) return;
      if (state.playhead?.playing) return;
      const place = placeOf(state);
      const text = JSON.stringify(place);
      if (text === this.text) return;
      this.text = text;
      writePlace(place, this.storage);
    });
  }
}
