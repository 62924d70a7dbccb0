// The panels' state: the core's revision-stamped snapshot (core/studio/snapshot.hpp) kept here
// part by part. After each frame the page asks for the parts changed since the revision it has;
// panels redraw when a part they show is among them, never by polling getters.
export const PARTS = Object.freeze(['tools', 'selection', 'playhead', 'models', 'sortingOrder', 'scene', 'tips',
  'groups', 'atFrame']);
// The pieces of the document the panels read as `state.document`.
const DOCUMENT_PARTS = new Set(['models', 'sortingOrder', 'scene', 'tips', 'groups']);

export class StudioState {
  constructor() {
    this.revision = -1;
    this.tools = null;      // the tool, what the paper shows, undo, picks, the pen's settings
    this.selection = null;  // the model selected, its sliders, the timeline's and Pose tool's instances
    this.playhead = null;   // the frame, playback, onion skins
    this.parts = {};        // the document's pieces as they came: models, sortingOrder, scene, tips, groups
    this.document = null;   // {name, models, sortingOrder, scene, timeline, tips, groups, deform}: a
                            // piece keeps its object while unchanged, so panels watch the pieces
    this.atFrame = null;    // values at the current frame
  }

  /// Brings the state up to date; the names of the parts that changed (empty when none did).
  update(core) {
    const changed = new Set();
    if (this.revision >= 0 && core.snapshotRevision() === this.revision) return changed;
    const s = core.snapshotSince(this.revision);
    let documentMoved = false;
    for (const part of PARTS) {
      if (s[part] === undefined) continue;
      if (DOCUMENT_PARTS.has(part)) { this.parts[part] = s[part]; documentMoved = true; } else this[part] = s[part];
      changed.add(part);
    }
    if (documentMoved) {
      const { models, sortingOrder, scene, tips, groups } = this.parts;
      this.document = { name: scene.name, models, sortingOrder, scene: scene.scene, timeline: scene.timeline, tips,
        groups: groups.groups, deform: groups.deform };
      changed.add('document');
    }
    this.revision = s.revision;
    return changed;
  }

  /// The model with this id in the document part, or null.
  model(id) { return this.document?.models.find((m) => m.id === id) ?? null; }
  /// The selected model, or null.
  selectedModel() { return this.model(this.selection?.selectedModel); }
  /// The instance the timeline shows, or null.
  timelineInstance() {
    return this.document?.scene.instances.find((i) => i.id === this.selection?.timelineInstance) ?? null;
  }
  /// A property's value at the current frame, from the frame part (undefined when not there).
  valueAt(object, property) {
    return this.atFrame?.values.find((v) => v.object === object && v.property === property)?.value;
  }
}
