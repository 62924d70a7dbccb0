// The Deform section: the two-stroke deformation's settings (lattice cells across and down,
// pieces N, reach D, local or global), which stroke the Deform tool expects next, and
// forgetting the source stroke. Settings are the core's (undoable, saved with the project); a
// refused value shows the core's message and the fields go back to the settings in force.
import { $, Watch } from './dom.js';

const FIELDS = { cellsX: 'deform-cells-x', cellsY: 'deform-cells-y', segments: 'deform-segments', reach: 'deform-reach' };

export class DeformPanel {
  constructor(studio, panels) {
    this.studio = studio;
    this.core = studio.core;
    this.panels = panels;
    this.watch = new Watch();
  }

  bind() {
    for (const [key, id] of Object.entries(FIELDS)) {
      $(id).addEventListener('change', (e) => this.set({ [key]: e.target.value.trim() === '' ? NaN : +e.target.value }));
    }
    for (const b of document.querySelectorAll('[data-deform-local]')) {
      b.addEventListener('click', () => this.set({ local: b.dataset.deformLocal === 'true' }));
    }
    $('deform-clear').addEventListener('click', () => this.clearSource());
  }

  /// Changes some settings, keeping the others: {cellsX, cellsY, segments, local, reach}.
  set(changes = {}) {
    const d = { ...this.core.deformSettings(), ...changes };
    const ok = this.studio.report(this.core.setDeformSettings(+d.cellsX, +d.cellsY, +d.segments, Boolean(d.local), +d.reach));
    this.#showFields(this.core.deformSettings());  // the settings in force, also after a refusal
    this.studio.requestFrame();
    return ok;
  }

  clearSource() { this.core.clearDeformSource(); this.studio.requestFrame(); }

  /// The settings in force and which stroke the tool expects, when they moved.
  refresh(state, changed) {
    const d = state.document.deform;
    const ready = state.tools.deformSourceReady;
    if (!this.watch.changed([d, ready, this.panels.tool])) return;
    for (const [key, id] of Object.entries(FIELDS)) {
      if (document.activeElement !== $(id)) $(id).value = d[key];
    }
    $('deform-reach').disabled = !d.local;
    this.#showLocal(d);
    $('deform-state').textContent = this.panels.tool !== 'deform' ? ''
      : ready ? 'now draw how it should bend' : 'draw along the part';
    $('deform-state').dataset.state = ready ? 'deformation' : 'source';
    $('deform-clear').disabled = !ready;
  }

  #showFields(d) {
    for (const [key, id] of Object.entries(FIELDS)) $(id).value = d[key];
    $('deform-reach').disabled = !d.local;
    this.#showLocal(d);
  }

  #showLocal(d) {
    for (const b of document.querySelectorAll('[data-deform-local]')) {
      b.setAttribute('aria-checked', String((b.dataset.deformLocal === 'true') === d.local));
    }
  }
}
