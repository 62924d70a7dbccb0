// window.inkbetween's emotion-group members (docs/faces.md "Emotion groups"): each goes through
// the Models section's Emotion groups as its controls do (refusals show in the status line) on
// the selected model, then draws a frame.
export function emotionGroupAutomation(studio, panel) {
  const core = studio.core;
  const done = (r) => { studio.renderNow(); return r; };
  return {
    emotionGroups: (modelId) => { const r = core.emotionGroups(modelId ?? core.selectedModel()); return r.ok ? r.value : null; },
    newEmotionGroup: (name = '') => done(panel.newFromCurrent(String(name))),
    renameEmotionGroup: (groupId, name) => done(panel.rename(String(groupId), String(name))),
    deleteEmotionGroup: (groupId) => done(panel.remove(String(groupId))),
    applyEmotionGroup: (groupId, amount = 100) => { panel.setAmount(Number(amount)); return done(panel.apply(String(groupId), Number(amount))); },
  };
}
