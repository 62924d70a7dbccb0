// Pan, zoom and rotation of the paper, and the canvas's HiDPI backing store. The core holds the
// view (screen CSS px = R(rotation) * scene px * zoom + pan, the rotation in degrees clockwise
// on screen; core/render/view_transform.hpp); this module does the camera arithmetic for
// gestures and keys and keeps the canvas sized to its box times devicePixelRatio.
export const MIN_ZOOM = 1 / 32;
export const MAX_ZOOM = 64;

export function clampZoom(z) { return Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, z)); }

/// One step of the keyboard's rotation (Krita's 4 and 6), degrees.
export const ROTATION_STEP = 15;

/// `degrees` within [-180, 180), as the core keeps it.
export function normalisedDegrees(degrees) {
  const d = (((degrees + 180) % 360) + 360) % 360 - 180;
  return Number.isFinite(d) ? d : 0;
}

/// The view after zooming by `factor` about the canvas point (x, y): that point stays put. The
/// rotation turns about the pan's origin, so it does not change the arithmetic.
export function zoomAbout(view, x, y, factor) {
  const zoom = clampZoom(view.zoom * factor);
  const f = zoom / view.zoom;
  return { ...view, panX: x - (x - view.panX) * f, panY: y - (y - view.panY) * f, zoom };
}

/// The view after turning the paper by `degrees` (clockwise on screen) about the canvas point
/// (x, y): that point stays put.
export function rotateAbout(view, x, y, degrees) {
  const a = (degrees * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const dx = view.panX - x, dy = view.panY - y;
  return { ...view, panX: x + c * dx - s * dy, panY: y + s * dx + c * dy,
    rotation: normalisedDegrees((view.rotation ?? 0) + degrees) };
}

/// Degrees the canvas point moved round (cx, cy) from `from` to `to`, within (-180, 180].
export function angleAround(cx, cy, from, to) {
  const d = Math.atan2(to.y - cy, to.x - cx) - Math.atan2(from.y - cy, from.x - cx);
  return normalisedDegrees((d * 180) / Math.PI);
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
  const a = ((view.rotation ?? 0) * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const dx = (x - view.panX) / view.zoom, dy = (y - view.panY) / view.zoom;
  return { x: c * dx + s * dy, y: -s * dx + c * dy };
}

/// Canvas point of a scene point.
export function toScreen(view, x, y) {
  const a = ((view.rotation ?? 0) * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return { x: (c * x - s * y) * view.zoom + view.panX, y: (s * x + c * y) * view.zoom + view.panY };
}

/// Applies view changes to the core and asks for a frame.
export class ViewController {
  constructor(core, requestFrame, onChange = () => {}) {
    this.core = core;
    this.requestFrame = requestFrame;
    this.onChange = onChange;
  }

  get() { return this.core.getView(); }

  /// The core refuses what is not a view (a pan or rotation that is not a finite number).
  set({ panX, panY, zoom, rotation }) {
    const r = this.core.setView(panX, panY, clampZoom(zoom), Number(rotation ?? this.get().rotation ?? 0));
    this.#changed();
    return r;
  }

  pan(dx, dy) {
    const v = this.get();
    this.set({ panX: v.panX + dx, panY: v.panY + dy, zoom: v.zoom });
  }

  zoomAbout(x, y, factor) { this.set(zoomAbout(this.get(), x, y, factor)); }

  rotateAbout(x, y, degrees) { this.set(rotateAbout(this.get(), x, y, degrees)); }

  /// Turn about the canvas centre (keys 4 and 6, R+drag).
  rotateBy(degrees) {
    const v = this.get();
    this.rotateAbout(v.widthCss / 2, v.heightCss / 2, degrees);
  }

  /// A drag from `from` to `to` (canvas CSS px) turns the paper about the canvas centre by the
  /// angle it swept round it (R+drag, Shift+Space+drag).
  turnDrag(from, to) {
    const v = this.get(), cx = v.widthCss / 2, cy = v.heightCss / 2;
    // Near the centre the angle is noise.
    if (Math.hypot(to.x - cx, to.y - cy) < 4 || Math.hypot(from.x - cx, from.y - cy) < 4) return;
    const d = angleAround(cx, cy, from, to);
    if (d !== 0) this.rotateAbout(cx, cy, d);
  }

  /// Upright again (key 5, the readout's button), about the canvas centre.
  resetRotation() { this.rotateBy(-(this.get().rotation ?? 0)); }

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
