// window.inkbetween: the surface tests and scripts drive the studio through (docs/automation.md).
export function makeAutomation({ ready, canvas }) {
  const api = { ready, canvas };
  return api;
}

/// Fills in the members once the core is running.
export function completeAutomation(api, { studio, panels, view, commands, files, animator, pose, models, timeline, tips, groups, deform }) {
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
    transformSelection: ({ dx = 0, dy = 0, rotate = 0, scaleX = 1, scaleY = 1 } = {}) => {
      core.transformSelection(dx, dy, rotate, scaleX, scaleY);
      frame();
    },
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
    // 2.5D models and animation
    models: () => core.models(),
    modelInfo: (id) => core.modelInfo(id ?? core.selectedModel()),
    createModel: (name) => { const id = models.newModel(name); frame(); return id; },
    setModelBlend: (blend, id) => { const ok = core.setModelBlend(id ?? core.selectedModel(), blend); frame(); return ok; },
    renameChannel: (channelId, name, id) => { const ok = core.renameChannel(id ?? core.selectedModel(), channelId, name); frame(); return ok; },
    selectModel: (id) => { const ok = core.selectModel(id ?? ''); frame(); return ok; },
    selectedModel: () => core.selectedModel(),
    setChannel: (id, value) => { const ok = pose.setChannel(id, value); frame(); return ok; },
    getChannels: () => core.getChannels(),
    poseState: () => core.poseState(),
    createExtreme: () => { const id = pose.createExtreme(); frame(); return id; },
    editExtreme: (id) => { const ok = pose.editExtreme(id); frame(); return ok; },
    sortingOrder: () => core.sortingOrder(),
    drawingPath: (i) => {
      const p = core.drawingPath(i);
      return p && { id: p.id, points: [...p.points], widths: [...p.widths], alphas: [...p.alphas] };
    },
    addInstance: () => { const id = timeline.addInstance(); frame(); return id; },
    scene: () => core.sceneInfo(),
    timeline: () => core.timelineInfo(),
    goToFrame: (n) => { const f = animator.goToFrame(n); frame(); return f; },
    frame: () => animator.frame,
    play: () => { animator.play(); },
    pause: () => { animator.pause(); frame(); return animator.frame; },
    playing: () => animator.playing,
    setLoop: (on) => animator.setLoop(on),
    setKey: ({ object, property, frame: f, value, interpolation = 'linear', tension = 0, continuity = 0, bias = 0 }) => {
      const ok = core.setKey(object, property, f ?? animator.frame, value, interpolation, tension, continuity, bias);
      frame();
      return ok;
    },
    deleteKey: (object, property, f) => { const ok = core.deleteKey(object, property, f); frame(); return ok; },
    moveKey: (object, property, from, to) => { const ok = core.moveKey(object, property, from, to); frame(); return ok; },
    setFps: (fps) => { const ok = core.setFps(fps); frame(); return ok; },
    setFrameCount: (n) => { const ok = core.setFrameCount(n); frame(); return ok; },
    setCameraView: (on) => { core.setCameraView(Boolean(on)); frame(); },
    cameraView: () => core.cameraView(),
    propertyValue: (object, property) => core.propertyValue(object, property),
    setProperty: (object, property, value) => { const ok = animator.setValue(object, property, value); frame(); return ok; },
    // Brushes: the core's brush style directly (the panel's ranges are narrower), render quality.
    setBrushStyle: (changes = {}) => {
      const b = { ...core.getBrushStyle(), ...changes };
      const ok = core.setBrushStyle(String(b.kind), +b.softness, +b.spacing, +b.flowRate, +b.jitter, String(b.tipId))
        && core.setBrushOpacity(+b.opacity);
      return ok ? { ok, brush: core.getBrushStyle() } : { ok, error: core.lastError() };
    },
    getBrushStyle: () => core.getBrushStyle(),
    // Brush tips, as the tip picker loads, chooses, renames and removes them.
    brushTips: () => core.brushTips(),
    loadBrushTip: (fileName, bytes) => { const id = tips.load(fileName, Uint8Array.from(bytes)); frame(); return id; },
    chooseBrushTip: (id) => { const ok = tips.choose(id); frame(); return ok; },
    renameBrushTip: (id, name) => { const ok = tips.rename(id, name); frame(); return ok; },
    removeBrushTip: (id) => { const ok = tips.remove(id); frame(); return ok; },
    setRenderQuality: (level) => { const ok = core.setRenderQuality(String(level)); frame(); return ok || core.lastError(); },
    renderQuality: () => core.renderQuality(),
    // Groups and deformation, as the Groups and Deform sections and the pose panel do them.
    setPickShape: (shape) => { const ok = groups.setPickShape(shape); frame(); return ok; },
    pickShape: () => core.pickShape(),
    pickedPointCount: () => core.pickedPointCount(),
    pointPick: () => core.pointPick(),
    clearPointPick: () => { core.clearPointPick(); frame(); },
    transformPoints: (t = {}) => { const ok = groups.transform(t); frame(); return ok; },
    pointPivot: () => core.pointPivot(),
    setPointPivot: (x, y) => { const ok = groups.setPivot(x, y); frame(); return ok; },
    groups: () => core.groups(),
    modelGroups: (id) => core.modelGroups(id ?? core.selectedModel()),
    saveGroup: (name, { exclusive = false } = {}) => { const id = groups.save(name, exclusive); frame(); return id; },
    restoreGroup: (id) => { const ok = groups.restore(id); frame(); return ok; },
    restoredGroup: () => core.restoredGroup(),
    renameGroup: (id, name) => { const ok = groups.rename(id, name); frame(); return ok; },
    deleteGroup: (id) => { const ok = groups.remove(id); frame(); return ok; },
    setGroupParent: (id, parentId) => { const ok = groups.setParent(id, parentId); frame(); return ok; },
    setGroupAnchor: (id, x, y) => { const ok = groups.setAnchor(id, x, y); frame(); return ok; },
    deformSettings: () => core.deformSettings(),
    setDeformSettings: (changes = {}) => { const ok = deform.set(changes); frame(); return ok; },
    deformSourceReady: () => core.deformSourceReady(),
    clearDeformSource: () => { deform.clearSource(); frame(); },
    toolMessage: () => core.toolMessage(),
    lastError: () => core.lastError(),
    setGroupAngle: (instanceId, groupId, degrees) => { const ok = pose.setGroupAngle(instanceId, groupId, degrees); frame(); return ok; },
    dabs: (i) => {
      const d = core.shownDabs(i);
      return Array.from({ length: d.length / 5 }, (_, k) => ({
        x: d[5 * k], y: d[5 * k + 1], radius: d[5 * k + 2], opacity: d[5 * k + 3], angle: d[5 * k + 4] }));
    },
  });
  return api;
}
