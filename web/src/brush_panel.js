// The brush kind (Solid / Paint / Air) and the dab settings of the Brush section: opacity,
// softness, spacing, flow rate (air), jitter and the pen's tilt on the tip. Changes go through
// Panels.setBrush, like the width and pressure controls, so they reach the next strokes and are
// remembered. Also the render quality of painted strokes: a setting of the view (not of a stroke
// or the project), remembered by the browser on its own key like the onion skin. The size and
// opacity keys (`[` `]`, `{` `}`) step the brush here and say where it stands in the status line.
import { stepBrushOpacity, stepBrushSize } from './brush.js';
import { $ } from './dom.js';

export const RENDER_QUALITIES = Object.freeze(['high', 'balanced', 'fast']);
const QUALITY_KEY = 'inkbetween.renderQuality';

/// data-testid -> [brush setting, how the value label reads]
const SLIDERS = {
  'brush-opacity': ['opacity', (v) => `${Math.round(v * 100)}%`],
  'brush-softness': ['softness', (v) => (v === 0 ? 'hard' : `${Math.round(v * 100)}%`)],
  'brush-spacing': ['spacing', (v) => `${Math.round(v * 100)}% of width`],
  'brush-flow': ['flowRate', (v) => `${Math.round(v)} dabs/s`],
  'brush-jitter': ['jitter', (v) => (v === 0 ? 'off' : `${Math.round(v * 100)}%`)],
  'brush-tilt-stretch': ['tiltStretch', (v) => (v === 0 ? 'off' : `${Math.round(v * 100)}%`)],
};

export class BrushPanel {
  constructor(studio, panels) {
    this.studio = studio;
    this.panels = panels;
    this.shownBrush = null;
    this.shownQuality = null;
  }

  bind() {
    for (const b of document.querySelectorAll('[data-brush-kind]')) {
      b.addEventListener('click', () => this.panels.setBrush({ kind: b.dataset.brushKind }));
    }
    for (const [id, [key]] of Object.entries(SLIDERS)) {
      $(id).addEventListener('input', (e) => this.panels.setBrush({ [key]: +e.target.value }));
    }
    $('brush-tilt-turns').addEventListener('change', (e) => this.panels.setBrush({ tiltTurns: e.target.checked }));
    $('render-quality').addEventListener('change', (e) => this.setQuality(e.target.value));
    this.setQuality(readQuality());
  }

  /// `[` (-1) / `]` (+1): Max width a step smaller or larger, Min width in proportion.
  stepSize(direction) {
    const changes = stepBrushSize(this.panels.brush, direction);
    const b = changes ? this.panels.setBrush(changes) : this.panels.brush;
    const bound = changes ? '' : direction > 0 ? ' (the largest)' : ' (the smallest)';
    this.studio.status.info(`Brush size ${+b.maxWidth.toFixed(2)} px${bound}`);
    return b.maxWidth;
  }

  /// `{` (-1) / `}` (+1): opacity 10% lower or higher.
  stepOpacity(direction) {
    const changes = stepBrushOpacity(this.panels.brush, direction);
    const b = changes ? this.panels.setBrush(changes) : this.panels.brush;
    const bound = changes ? '' : direction > 0 ? ' (opaque)' : ' (the lowest by key; the slider goes lower)';
    this.studio.status.info(`Brush opacity ${Math.round(b.opacity * 100)}%${bound}`);
    return b.opacity;
  }

  /// Sets how finely painted strokes are rendered ('high', 'balanced', 'fast') and remembers it.
  setQuality(level) {
    const r = this.studio.core.setRenderQuality(String(level));
    this.studio.report(r);
    this.studio.requestFrame();
    return r.ok;
  }

  /// The panel's brush, whoever changed it (a control, automation, a restore), and the core's
  /// render quality when the tools' part moved.
  refresh(state, changed) {
    const b = this.panels.brush;
    if (this.shownBrush !== b) {
      this.shownBrush = b;
      for (const btn of document.querySelectorAll('[data-brush-kind]')) {
        btn.setAttribute('aria-checked', String(btn.dataset.brushKind === b.kind));
      }
      for (const [id, [key, label]] of Object.entries(SLIDERS)) {
        $(id).value = b[key];
        const shown = document.querySelector(`[data-for="${id}"]`);
        if (shown) shown.textContent = label(b[key]);
      }
      $('brush-tilt-turns').checked = Boolean(b.tiltTurns);
      // Dab settings mean nothing to the solid line; flow only to the airbrush.
      document.body.dataset.brushKind = b.kind;
    }
    if (!changed.has('tools')) return;
    const level = state.tools.renderQuality;
    if (level === this.shownQuality) return;
    this.shownQuality = level;
    $('render-quality').value = level;
    try { localStorage.setItem(QUALITY_KEY, level); } catch { /* private mode */ }
  }
}

function readQuality() {
  try {
    const level = localStorage.getItem(QUALITY_KEY);
    return RENDER_QUALITIES.includes(level) ? level : 'high';
  } catch { return 'high'; }
}
