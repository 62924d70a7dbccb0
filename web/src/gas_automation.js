// window.inkbetween's gas members (chapter 9, docs/gas.md): each goes through the Gas section as
// its controls do (refusals show in the status line), then draws a frame. `modelId` defaults to
// the phenomenon the Gas section shows.
export function gasAutomation(studio, gas) {
  const core = studio.core;
  const done = (r) => { studio.renderNow(); return r; };
  const shown = (id) => id ?? gas.view?.modelId ?? '';
  return {
    newPhenomenon: () => done(gas.newPhenomenon()),
    gasInfo: (modelId) => { const r = core.gasInfo(shown(modelId)); return r.ok ? r.value : null; },
    gasSettings: (modelId) => { const r = core.gasInfo(shown(modelId)); return r.ok ? JSON.parse(r.value.settings) : null; },
    gasRules: () => core.gasRules(),
    // Any of the file's "gas" fields: {rate: 30}, {physics: {enabled: true}}; true when applied.
    setGasSettings: (patch = {}) => done(gas.setSettings(patch)),
    // Ticks (on) or unticks a model in "components", "speedlines" or "afterPhysics".
    setGasComponent: (list, modelId, on = true) => done(gas.setComponent(String(list), String(modelId), Boolean(on))),
    drawGasPart: (role) => done(gas.drawPart(String(role))),
    clearGasPart: (role) => done(gas.clearPart(String(role))),
  };
}
