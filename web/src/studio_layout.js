// The studio's layout, wired: the panel's sections for the tool in hand, the panel as a
// drawer or beside the paper, the timeline's rows folded or shown, and the theme.
import { Layout } from './layout.js';
import { PanelSections } from './panel_sections.js';
import { Theme } from './theme.js';

const $ = (id) => document.querySelector(`[data-testid="${id}"]`);

export function bindLayout(studio, panels) {
  const theme = new Theme(document.documentElement, $('theme-toggle'));
  theme.bind();
  const layout = new Layout(document.body, { panelButton: $('panel-toggle'), timelineButton: $('tl-toggle'), scrim: $('drawer-scrim') });
  layout.onChange = () => studio.requestFrame();
  layout.bind();
  const sections = new PanelSections($('panel'));
  sections.bind();
  studio.onFrame((state) => sections.show(panels.tool, { model: Boolean(state.selectedModel()), camera: state.playhead.cameraView }));
  return { theme, layout, sections };
}
