// The panels' state: the core's revision-stamped snapshot (core/studio/snapshot.hpp) kept here
// part by part. After each frame the page asks for the parts changed since the revision it has;
// panels redraw when a part they show is among them, never by polling getters.
export const PARTS = Object.freeze(['session', 'document', 'atFrame']);

export class StudioState {
  constructor() {
    this.revision = -1;
    this.session = null;
    this.document = null;
    this.atFrame = null;
  }

  /// Brings the state up to date; the names of the parts that changed (empty when none did).
  update(core) {
    const changed = new Set();
    if (this.revision >= 0 && core.revision() === this.revision) return changed;
    const s = core.snapshotSince(this.revision);
    for (const part of PARTS) {
      if (s[part] === undefined) continue;
      this[part] = s[part];
      changed.add(part);
    }
    this.revision = s.revision;
    return changed;
  }

  /// The model with this id in the document part, or null.
  model(id) { return this.document?.models.find((m) => m.id === id) ?? null; }
  /// The selected model, or null.
  selectedModel() { return this.model(this.session?.selectedModel); }
  /// The instance the timeline shows, or null.
  timelineInstance() {
    return this.document?.scene.instances.find((i) => i.id === this.session?.timelineInstance) ?? null;
  }
  /// A property's value at the current frame, from the frame part (undefined when not there).
  valueAt(object, property) {
    return this.atFrame?.values.find((v) => v.object === object && v.property === property)?.value;
  }
}
