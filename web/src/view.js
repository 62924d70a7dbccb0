// Pan and zoom of the paper, and the canvas's HiDPI backing store. The core holds the view
// (screen CSS px = scene px * zoom + pan); this module does the camera arithmetic for gestures
// and keys and keeps the canvas sized to its box times devicePixelRatio.
export const MIN_ZOOM = 1 / 32;
export const MAX_ZOOM = 64;

export function clampZoom(z) { return Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, z)); }

/// The view after zooming by `factor` about the canvas point (x, y): that point stays put.
export function zoomAbout(view, x, y, factor) {
  const zoom = clampZoom(view.zoom * factor);
  const f = zoom / view.zoom;
  return { panX: x - (x - view.panX) * f, panY: y - (y - view.panY) * f, zoom };
}

/// Zoom factor for one wheel event: about 10% per notch of a mouse wheel, smooth for trackpads
/// (whose pinch arrives as ctrl+wheel with small deltas).
export function wheelZoomFactor(e) {
  const lines = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
  const dy = e.deltaY * lines;
  return Math.exp(-dy * (e.ctrlKey ? 0.01 : 0.0015));
}

/// Scene point under a canvas point.
export function toScene(view, x, y) {
  return { x: (x - view.panX) / view.zoom, y: (y - view.panY) / view.zoom };
}

/// Applies view changes to the core and asks for a frame.
export class ViewController {
  constructor(core, requestFrame, onChange = () => {}) {
    this.core = core;
    this.requestFrame = requestFrame;
    this.onChange = onChange;
  }

  get() { return this.core.getView(); }

  set({ panX, panY, zoom }) {
    this.core.setView(panX, panY, clampZoom(zoom));
    this.#changed();
  }

  pan(dx, dy) {
    const v = this.get();
    this.set({ panX: v.panX + dx, panY: v.panY + dy, zoom: v.zoom });
  }

  zoomAbout(x, y, factor) { this.set(zoomAbout(this.get(), x, y, factor)); }

  /// Zoom about the canvas centre (keys and buttons).
  zoomBy(factor) {
    const v = this.get();
    this.zoomAbout(v.widthCss / 2, v.heightCss / 2, factor);
  }

  fitToDrawing() { this.core.fitToDrawing(); this.#changed(); }

  #changed() { this.requestFrame(); this.onChange(this.get()); }
}

/// Keeps `canvas` backing store = its CSS size x devicePixelRatio, telling the core each time.
export function trackCanvasSize(canvas, core, requestFrame) {
  const apply = () => {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * dpr));
    const h = Math.max(1, Math.round(r.height * dpr));
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    core.resize(Math.max(1, r.width), Math.max(1, r.height), dpr);
    requestFrame();
  };
  new ResizeObserver(apply).observe(canvas);
  window.addEventListener('resize', apply);  // devicePixelRatio changes (browser zoom, screens)
  apply();
  return apply;
}
