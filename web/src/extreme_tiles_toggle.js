// The toggle "All extremes side by side" (dissertation 5.3.3; docs/approximate-3d.md): the
// paper shows every extreme of the selected model in its own tile, and a pen stroke in a tile
// edits (or paints) that extreme, the others redrawing at once. The core keeps the mode
// (Studio::setExtremeTiles); this button only asks for it and shows whether it is on.
import { $ } from './dom.js';

export class ExtremeTilesToggle {
  constructor(studio) {
    this.studio = studio;
    this.core = studio.core;
  }

  bind() {
    this.button = $('extreme-tiles');
    this.button.addEventListener('click', () => this.set(!this.core.extremeTilesOn()));
  }

  /// Turns the mode on or off; a refusal (no model selected, no extremes) says why.
  set(on) {
    const r = this.core.setExtremeTiles(on);
    this.studio.report(r);
    this.studio.requestFrame();
    return r;
  }

  refresh(state) {
    const on = this.core.extremeTilesOn();
    this.button.setAttribute('aria-pressed', String(on));
    // Off, it needs a model with extremes to turn on; on, it can always be turned off.
    this.button.disabled = !on && !(state.selectedModel()?.extremes?.length);
  }
}
