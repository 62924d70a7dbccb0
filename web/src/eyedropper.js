// The eyedropper (I, or the button in the Brush section): armed for one pick, a tap on a stroke
// takes the colour it shows there (its line, or its fill inside a filled closed stroke; the
// core's Studio::strokeColourAt) into the brush, and the tool in hand is back. A tap on empty
// paper says so and stays armed; Escape or choosing a tool cancels. While armed the canvas's
// presses go here, not to the pointer router, so nothing is drawn.
import { rgbToHex } from './brush.js';

export class Eyedropper {
  constructor(studio, canvas, panels, recents, button) {
    this.studio = studio;
    this.canvas = canvas;
    this.panels = panels;
    this.recents = recents;
    this.button = button;
    this.armed = false;
    this.swallowed = null;  // the pointer of the pick: its moves and lift are not the router's either
  }

  bind() {
    this.button.addEventListener('click', () => (this.armed ? this.cancel() : this.arm()));
    // Capturing listeners on the canvas run before the router's (input.js) and stop it.
    const take = (handler) => (e) => {
      if (!(this.armed || this.swallowed === e.pointerId)) return;
      e.stopImmediatePropagation();
      e.preventDefault();
      handler(e);
    };
    this.canvas.addEventListener('pointerdown', take((e) => {
      this.swallowed = e.pointerId;
      const r = this.canvas.getBoundingClientRect();
      this.pickAt(e.clientX - r.left, e.clientY - r.top);
    }), { capture: true });
    this.canvas.addEventListener('pointermove', take(() => {}), { capture: true });
    for (const type of ['pointerup', 'pointercancel']) {
      this.canvas.addEventListener(type, take(() => { this.swallowed = null; }), { capture: true });
    }
  }

  arm() {
    this.#show(true);
    this.studio.status.info('Eyedropper: tap a stroke to take its colour (Escape cancels).');
    return true;
  }

  /// Disarms; whether it was armed (Escape then does nothing else).
  cancel({ quiet = false } = {}) {
    if (!this.armed) return false;
    this.#show(false);
    if (!quiet) this.studio.status.info('Eyedropper cancelled: the colour is unchanged.');
    return true;
  }

  /// The pick at a canvas point (CSS px): the colour taken ({hex, r, g, b, a, fill, strokeId}), or
  /// null (empty paper, or a point the core refuses).
  pickAt(x, y) {
    const r = this.studio.core.strokeColourAt(+x, +y);
    if (!this.studio.report(r)) return null;
    if (!r.value) {
      this.studio.status.info('No stroke there: the colour is unchanged. Tap a stroke, or Escape to cancel.');
      return null;
    }
    const c = r.value;
    const hex = rgbToHex(c.r, c.g, c.b);
    this.panels.setBrush({ color: hex });
    this.recents.add(hex);
    this.#show(false);
    this.studio.status.info(`Took the ${c.fill ? 'fill' : 'line'} colour ${hex}.`);
    return { hex, ...c };
  }

  #show(on) {
    this.armed = on;
    this.canvas.classList.toggle('eyedropper', on);
    this.button.setAttribute('aria-pressed', String(on));
  }
}
