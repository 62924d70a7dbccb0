// window.inkbetween: the surface tests and scripts drive the studio through (docs/automation.md).
export function makeAutomation({ ready, canvas }) {
  const api = { ready, canvas };
  return api;
}

/// Fills in the members once the core is running.
export function completeAutomation(api, { studio, panels, view, commands, files }) {
  const core = studio.core;
  const frame = () => studio.renderNow();
  Object.assign(api, {
    getProject: () => studio.getProject(),
    loadProject: (objectOrText) => { const r = studio.open(objectOrText); frame(); return r; },
    newProject: () => { studio.newProject(); frame(); },
    stats: () => core.stats(),
    renderNow: frame,
    setTool: (name) => panels.setTool(name),
    getTool: () => panels.tool,
    undo: () => { const r = core.undo(); frame(); return r; },
    redo: () => { const r = core.redo(); frame(); return r; },
    canUndo: () => core.canUndo(),
    canRedo: () => core.canRedo(),
    setBrush: (changes = {}) => panels.setBrush(changes),
    getBrush: () => ({ ...panels.brush }),
    setView: (v) => { view.set({ ...view.get(), ...v }); frame(); return view.get(); },
    getView: () => view.get(),
    fitToDrawing: () => { view.fitToDrawing(); frame(); return view.get(); },
    selectAll: () => { commands['selection.all'](); frame(); return core.selectionCount(); },
    clearSelection: () => { core.clearSelection(); frame(); },
    selectionCount: () => core.selectionCount(),
    deleteSelection: () => { core.deleteSelection(); frame(); },
    duplicateSelection: () => { core.duplicateSelection(); frame(); },
    strokePath: (i) => {
      const p = core.strokePath(i);
      return p && { id: p.id, points: [...p.points], widths: [...p.widths], alphas: [...p.alphas] };
    },
    revision: () => core.documentRevision(),
    autosaveNow: () => studio.autosave.flush(),
    autosavePending: () => studio.autosave.pending,
    message: () => ({ text: studio.status.text, kind: studio.status.kind }),
    openExample: (i = 0) => files.openExample(files.examples[i].url),
    projectName: () => studio.name,
  });
  return api;
}
