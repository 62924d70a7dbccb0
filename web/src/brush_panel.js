// The brush kind (Solid / Paint / Air) and the dab settings of the Brush section: opacity,
// softness, spacing, flow rate (air) and jitter. Changes go through Panels.setBrush, like the
// width and pressure controls, so they reach the next strokes and are remembered.
import { $, RenderGate } from './dom.js';

/// data-testid -> [brush setting, how the value label reads]
const SLIDERS = {
  'brush-opacity': ['opacity', (v) => `${Math.round(v * 100)}%`],
  'brush-softness': ['softness', (v) => (v === 0 ? 'hard' : `${Math.round(v * 100)}%`)],
  'brush-spacing': ['spacing', (v) => `${Math.round(v * 100)}% of width`],
  'brush-flow': ['flowRate', (v) => `${Math.round(v)} dabs/s`],
  'brush-jitter': ['jitter', (v) => (v === 0 ? 'off' : `${Math.round(v * 100)}%`)],
};

export class BrushPanel {
  constructor(studio, panels) {
    this.studio = studio;
    this.panels = panels;
    this.gate = new RenderGate();
  }

  bind() {
    for (const b of document.querySelectorAll('[data-brush-kind]')) {
      b.addEventListener('click', () => this.panels.setBrush({ kind: b.dataset.brushKind }));
    }
    for (const [id, [key]] of Object.entries(SLIDERS)) {
      $(id).addEventListener('input', (e) => this.panels.setBrush({ [key]: +e.target.value }));
    }
    this.refresh();
  }

  /// Shows the settings after each frame (whoever changed them: a control, automation, a restore).
  refresh() {
    const b = this.panels.brush;
    if (!this.gate.changed('brush', JSON.stringify(b))) return;
    for (const btn of document.querySelectorAll('[data-brush-kind]')) {
      btn.setAttribute('aria-checked', String(btn.dataset.brushKind === b.kind));
    }
    for (const [id, [key, label]] of Object.entries(SLIDERS)) {
      $(id).value = b[key];
      const shown = document.querySelector(`[data-for="${id}"]`);
      if (shown) shown.textContent = label(b[key]);
    }
    // Dab settings mean nothing to the solid line; flow only to the airbrush.
    document.body.dataset.brushKind = b.kind;
  }
}
