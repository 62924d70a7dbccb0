// window.inkbetween's tree members (level 3, chapter 8): each goes through the Trees section
// or the Models section's Tree repository as its controls do (refusals show in the status
// line), then draws a frame. `modelId` defaults to the tree the Trees section shows.
export function treeAutomation(studio, trees, models) {
  const core = studio.core;
  const frame = () => studio.renderNow();
  const done = (r) => { frame(); return r; };
  const tree = (id) => id ?? trees.view?.modelId ?? '';
  return {
    treePresets: () => core.treePresets(),
    addTree: (presetId = 'deciduous') => done(trees.addTree(presetId)),
    treeInfo: (modelId) => { const r = core.treeInfo(tree(modelId)); return r.ok ? r.value : null; },
    // The tree the Trees section shows: {ok} or {ok: false, error, line, column}, as the Rules box shows it.
    setTreeRules: (text) => done(trees.applyRules(String(text))),
    setTreeSettings: (settings = {}) => done(trees.setSettings(settings)),
    newTreeSeed: () => done(trees.newSeed()),
    setTreeKeyed: (property, value, { key = false } = {}) => done(trees.setKeyed(String(property), +value, { key })),
    // Of the selected model, as the Models section's Tree repository sets it.
    setTreeRole: (role) => done(models.setTreeRole(role)),
    treeRole: (modelId) => core.treeRole(modelId ?? core.selectedModel()),
  };
}
