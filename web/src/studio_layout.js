// The studio's layout, wired: the panel's sections for the tool in hand, the panel as a
// drawer or beside the paper, the timeline's rows folded or shown, and the theme.
import { Layout } from './layout.js';
import { PanelSections } from './panel_sections.js';
import { Theme } from './theme.js';

const $ = (id) => document.querySelector(`[data-testid="${id}"]`);

/// The theme and the layout, before the core loads, so the page never starts in the wrong ones.
export function bindChrome() {
  const theme = new Theme(document.documentElement, $('theme-toggle'));
  theme.bind();
  const layout = new Layout(document.body, { panel: $('panel'), panelButton: $('panel-toggle'), timelineButton: $('tl-toggle'), scrim: $('drawer-scrim') });
  layout.bind();
  return { theme, layout };
}

/// The panel's sections follow the tool in hand and what the paper shows; the paper is redrawn
/// when the layout gives it more or less room.
export function bindLayout(studio, panels, { layout }) {
  layout.onChange = () => studio.requestFrame();
  const sections = new PanelSections($('panel'));
  sections.bind();
  // The phenomena: the model list's flags (the snapshot's models do not carry them), asked again
  // only when the models changed.
  let listed = null, phenomena = new Set();
  const isGas = (state, id) => {
    if (listed !== state.document?.models) {
      listed = state.document?.models;
      phenomena = new Set(studio.core.models().filter((m) => m.gas).map((m) => m.id));
    }
    return Boolean(id) && phenomena.has(id);
  };
  studio.onFrame((state) => sections.show(panels.tool, { model: Boolean(state.selectedModel()), camera: state.playhead.cameraView,
    tree: Boolean(state.selectedModel()?.tree || state.model(state.timelineInstance()?.modelId)?.tree),
    gas: isGas(state, state.selection?.selectedModel) || isGas(state, state.timelineInstance()?.modelId) }));
  return sections;
}
