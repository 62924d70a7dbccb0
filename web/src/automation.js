// window.inkbetween: the surface tests and scripts drive the studio through (docs/automation.md).
// Members go through the panels as their controls do; a refused call returns false, '' or null
// as documented and its reason shows in the status line (message()).
import { readAutosave } from './autosave.js';
import { rgbToHex } from './brush.js';

export function makeAutomation({ ready, canvas }) {
  const api = { ready, canvas };
  return api;
}

const copyPath = (p) => p && { id: p.id, points: [...p.points], widths: [...p.widths], alphas: [...p.alphas], opacity: p.opacity };

/// Fills in the members once the core is running.
export function completeAutomation(api, { studio, panels, view, commands, files, animator, sliders, models, timeline, tips, groups, deform, exporter,
  penMode, eyedropper, recents, layout, sections, theme }) {
  const core = studio.core;
  const frame = () => studio.renderNow();
  // A call's result as the documented boolean, its refusal in the status line; a frame after it.
  const done = (r) => { const ok = studio.report(r); frame(); return ok; };
  const selected = (id) => id ?? core.selectedModel();
  Object.assign(api, {
    getProject: () => studio.getProject(),
    projectText: () => studio.projectText(),
    loadProject: (objectOrText) => { const r = studio.open(objectOrText); if (r.ok) files.forgetFile(); frame(); return r; },
    newProject: () => { studio.newProject(); files.forgetFile(); frame(); },
    stats: () => studio.stats(),
    inkLatency: ({ clear = false } = {}) => { const f = studio.inkLatency.figures(); if (clear) studio.inkLatency.clear(); return f; },
    renderNow: frame,
    snapshot: () => {
      frame();
      const { revision, tools, selection, playhead, document, atFrame } = studio.state;
      return { revision, tools, selection, playhead, document, atFrame };
    },
    output: () => core.sceneInfo().camera.output,
    setOutput: (changes = {}) => {
      const o = { ...core.sceneInfo().camera.output, ...changes };
      const r = core.setOutput(o.width, o.height, o.background, o.safeArea);
      studio.report(r);
      frame();
      return r.ok ? { ok: true, output: core.sceneInfo().camera.output } : r;
    },
    openExport: () => { exporter.open(); return true; },
    exportFile: async (options = {}) => {
      const r = await exporter.start({ ...options, download: false });
      if (!r.ok) return r;
      const bytes = new Uint8Array(await r.blob.arrayBuffer());
      let binary = '';
      for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return { ok: true, name: r.name, type: r.blob.type, size: bytes.length, frames: r.frames, base64: btoa(binary) };
    },
    cancelExport: () => { exporter.job && (exporter.job.cancel = true); return exporter.running; },
    setTool: (name) => panels.setTool(name),
    getTool: () => panels.tool,
    undo: () => done(core.undo()),
    redo: () => done(core.redo()),
    canUndo: () => core.canUndo(),
    canRedo: () => core.canRedo(),
    setBrush: (changes = {}) => panels.setBrush(changes),
    getBrush: () => ({ ...panels.brush }),
    // Pen mode, the eyedropper and the recent colours, as their controls and keys do them.
    penMode: () => studio.router.penMode,
    setPenMode: (on) => penMode.set(Boolean(on)),
    layoutState: () => ({ ...layout.state(), theme: theme.theme, drawerOpen: layout.drawerOpen, sections: sections.state() }),
    strokeColourAt: (x, y) => {
      const r = core.strokeColourAt(+x, +y);
      if (!studio.report(r) || !r.value) return null;
      return { hex: rgbToHex(r.value.r, r.value.g, r.value.b), ...r.value };
    },
    armEyedropper: () => eyedropper.arm(),
    eyedropperArmed: () => eyedropper.armed,
    recentColours: () => [...recents.colours],
    setView: (v) => { view.set({ ...view.get(), ...v }); frame(); return view.get(); },
    getView: () => view.get(),
    fitToDrawing: () => { view.fitToDrawing(); frame(); return view.get(); },
    selectAll: () => { commands['selection.all'](); frame(); return core.selectionCount(); },
    clearSelection: () => { core.clearSelection(); frame(); },
    selectionCount: () => core.selectionCount(),
    deleteSelection: () => { done(core.deleteSelection()); },
    duplicateSelection: () => { done(core.duplicateSelection()); },
    toggleClosed: () => done(core.toggleClosed()),
    oversketchPreview: () => core.oversketchPreview(),
    transformSelection: ({ dx = 0, dy = 0, rotate = 0, scaleX = 1, scaleY = 1 } = {}) => {
      done(core.transformSelection(+dx, +dy, +rotate, +scaleX, +scaleY));
    },
    strokePath: (i) => { const p = copyPath(core.strokePath(i)); delete p?.opacity; return p; },
    revision: () => core.documentRevision(),
    autosaveNow: () => studio.autosave.flush(),
    autosavePending: () => studio.autosave.pending,
    autosaveState: () => ({ owner: studio.autosave.owner.state, writes: studio.autosave.writes, ...studio.autosave.figures }),
    autosavedText: async () => (await readAutosave(core))?.text ?? null,
    autosaveTakeOver: () => studio.autosave.takeOver(),
    message: () => ({ text: studio.status.text, kind: studio.status.kind }),
    openExample: (i = 0) => files.openExample(files.examples[i].url, { ask: false }),
    projectName: () => studio.name,
    // 2.5D models and animation
    models: () => core.models(),
    modelInfo: (id) => core.modelInfo(selected(id)),
    createModel: (name) => { const id = models.newModel(name); frame(); return id; },
    setModelBlend: (blend, id) => done(core.setModelBlend(selected(id), String(blend))),
    renameChannel: (channelId, name, id) => done(core.renameChannel(selected(id), channelId, String(name))),
    // Facial emotion channels (docs/faces.md): the new channel's id, or '' (the reason in the status line).
    addEmotionChannel: (name, parts, id) => {
      const r = core.addEmotionChannel(selected(id), String(name), parts);
      done(r);
      return r.ok ? r.value : '';
    },
    setEmotionChannelParts: (channelId, parts, id) => done(core.setEmotionChannelParts(selected(id), channelId, parts)),
    selectModel: (id) => done(core.selectModel(id ?? '')),
    selectedModel: () => core.selectedModel(),
    setChannel: (id, value) => { const ok = sliders.setChannel(id, value); frame(); return ok; },
    getChannels: () => {
      const s = core.sliders();
      const m = core.modelInfo(s.model);
      return Object.fromEntries((m?.channels ?? []).map((c, i) => [c.id, s.coords[i]]));
    },
    sliders: () => core.sliders(),
    createExtreme: () => { const id = sliders.createExtreme(); frame(); return id; },
    editExtreme: (id) => { const ok = sliders.editExtreme(id); frame(); return ok; },
    sortingOrder: () => core.sortingOrder(),
    drawingPath: (i) => copyPath(core.drawingPath(i)),
    addInstance: () => { const id = timeline.addInstance(); frame(); return id; },
    scene: () => core.sceneInfo(),
    timeline: () => core.timelineInfo(),
    goToFrame: (n) => { const f = animator.goToFrame(n); frame(); return f; },
    frame: () => animator.frame,
    play: () => { animator.play(); },
    pause: () => { animator.pause(); frame(); return animator.frame; },
    playing: () => animator.playing,
    setLoop: (on) => animator.setLoop(on),
    setKey: ({ object, property, frame: f, value, interpolation = 'linear', tension = 0, continuity = 0, bias = 0 }) =>
      done(core.setKey(object, property, f ?? animator.frame, +value, String(interpolation), +tension, +continuity, +bias)),
    deleteKey: (object, property, f) => done(core.deleteKey(object, property, +f)),
    moveKey: (object, property, from, to) => done(core.moveKey(object, property, +from, +to)),
    setFps: (fps) => done(core.setFps(+fps)),
    setFrameCount: (n) => done(core.setFrameCount(+n)),
    setCameraView: (on) => { core.setCameraView(Boolean(on)); frame(); },
    cameraView: () => core.cameraView(),
    removeMotionPath: (id) => done(core.removeMotionPath(id ?? animator.currentInstance()?.id ?? '')),
    instancePositionAt: (id, f) => { const r = core.instancePositionAt(String(id), +f); return r.ok ? r.value : null; },
    propertyValue: (object, property) => { const r = core.propertyValue(object, property); return r.ok ? r.value : null; },
    setProperty: (object, property, value) => { const ok = animator.setValue(object, property, value); frame(); return ok; },
    // Brushes: the core's brush style directly (the panel's ranges are narrower), render quality.
    setBrushStyle: (changes = {}) => {
      const b = { ...core.getBrushStyle(), ...changes };
      const style = { kind: String(b.kind), softness: +b.softness, spacing: +b.spacing, flowRate: +b.flowRate,
        jitter: +b.jitter, tipId: String(b.tipId), tiltTurns: Boolean(b.tiltTurns), tiltStretch: +b.tiltStretch };
      let r = core.setBrushStyle(style);
      if (r.ok) r = core.setBrushOpacity(+b.opacity);
      return r.ok ? { ok: true, brush: core.getBrushStyle() } : { ok: false, error: r.error };
    },
    getBrushStyle: () => core.getBrushStyle(),
    // Brush tips, as the tip picker loads, chooses, renames and removes them.
    brushTips: () => core.brushTips(),
    loadBrushTip: (fileName, bytes) => { const id = tips.load(fileName, Uint8Array.from(bytes)); frame(); return id; },
    chooseBrushTip: (id) => { const ok = tips.choose(id); frame(); return ok; },
    renameBrushTip: (id, name) => { const ok = tips.rename(id, name); frame(); return ok; },
    removeBrushTip: (id) => { const ok = tips.remove(id); frame(); return ok; },
    setRenderQuality: (level) => { const r = core.setRenderQuality(String(level)); frame(); return r.ok || r.error; },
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
    modelGroups: (id) => { const r = core.modelGroups(selected(id)); return r.ok ? r.value : null; },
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
    setGroupAngle: (instanceId, groupId, degrees) => { const ok = sliders.setGroupAngle(instanceId, groupId, degrees); frame(); return ok; },
    setGroupLimits: (id, { on, min, max } = {}) => { const ok = groups.setLimits(id, on, min, max); frame(); return ok; },
    setGroupChainLength: (n) => { const ok = sliders.setGroupChainLength(n); frame(); return ok; },
    groupChainLength: () => core.groupChainLength(),
    dabs: (i) => {
      const d = core.shownDabs(i);
      return Array.from({ length: d.length / 6 }, (_, k) => ({
        x: d[6 * k], y: d[6 * k + 1], radius: d[6 * k + 2], opacity: d[6 * k + 3], angle: d[6 * k + 4],
        stretch: d[6 * k + 5] }));
    },
  });
  return api;
}
