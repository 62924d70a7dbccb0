// Brush settings as the panel shows them, and how they reach the core.
export const DEFAULT_BRUSH = Object.freeze({
  color: '#1c1c22',
  minWidth: 0.5,
  maxWidth: 6,
  pressure: true,       // pressure drives width (pen only; a mouse draws at maxWidth)
  gamma: 1,             // pressure curve: width = min + (max - min) * p^gamma
  pressureOpacity: false,
  minOpacity: 0.2,
  stabiliser: 0,        // 0 off .. 1 strongest
  tolerance: 1,         // scene px
  fillClosed: false,
  fillColor: '#f2c14e',
  eraserMode: 'whole',  // 'whole' | 'partial'
  eraserSize: 12,       // CSS px radius
  showStructure: false,
  oversketch: true,     // drawing along a stroke corrects it (core/editor/oversketch.hpp)
  // How the stroke is painted (core/stroke/brush_style.hpp); the diameter is the width above.
  kind: 'solid',        // 'solid' | 'paint' | 'air'
  opacity: 1,           // the colour's alpha: one paint stroke never covers more than this
  softness: 0,          // 0 hard round tip .. 1 soft to its centre
  spacing: 0.25,        // between dabs, as a fraction of the diameter
  flowRate: 20,         // airbrush: dabs per second of drawing, moving or resting
  jitter: 0,            // random offset of each dab, as a fraction of its radius
  tiltTurns: false,     // the tip turns with the pen's azimuth (paint and air)
  tiltStretch: 0,       // 0..1: the tip stretches as the pen lies down
});

export const BRUSH_KINDS = Object.freeze(['solid', 'paint', 'air']);

/// '#rrggbb' -> [r, g, b] in 0..1.
export function hexToRgb(hex) {
  const m = /^#?([0-9a-f]{6})$/i.exec(String(hex).trim());
  if (!m) return null;
  const n = parseInt(m[1], 16);
  return [(n >> 16) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

/// Merges `changes` into `brush`, keeping values in range; returns the new settings.
export function mergeBrush(brush, changes) {
  const b = { ...brush, ...changes };
  const num = (v, lo, hi, fallback) => (Number.isFinite(+v) ? Math.min(hi, Math.max(lo, +v)) : fallback);
  b.minWidth = num(b.minWidth, 0.05, 200, brush.minWidth);
  b.maxWidth = num(b.maxWidth, 0.05, 200, brush.maxWidth);
  if (b.minWidth > b.maxWidth) [b.minWidth, b.maxWidth] = [b.maxWidth, b.minWidth];
  b.gamma = num(b.gamma, 0.1, 5, brush.gamma);
  b.minOpacity = num(b.minOpacity, 0, 1, brush.minOpacity);
  b.stabiliser = num(b.stabiliser, 0, 1, brush.stabiliser);
  b.tolerance = num(b.tolerance, 0.05, 20, brush.tolerance);
  b.eraserSize = num(b.eraserSize, 1, 200, brush.eraserSize);
  if (!hexToRgb(b.color)) b.color = brush.color;
  if (!hexToRgb(b.fillColor)) b.fillColor = brush.fillColor;
  if (b.eraserMode !== 'partial') b.eraserMode = 'whole';
  if (!BRUSH_KINDS.includes(b.kind)) b.kind = BRUSH_KINDS.includes(brush.kind) ? brush.kind : 'solid';
  b.opacity = num(b.opacity, 0.01, 1, brush.opacity);
  b.softness = num(b.softness, 0, 1, brush.softness);
  b.spacing = num(b.spacing, 0.02, 2, brush.spacing);
  b.flowRate = num(b.flowRate, 0, 200, brush.flowRate);
  b.jitter = num(b.jitter, 0, 1, brush.jitter);
  b.tiltStretch = num(b.tiltStretch, 0, 1, brush.tiltStretch ?? 0);
  for (const k of ['pressure', 'pressureOpacity', 'fillClosed', 'showStructure', 'oversketch', 'tiltTurns']) b[k] = Boolean(b[k]);
  return b;
}

/// Hands the panel's settings to the core; the first refusal's reason, if any ("" when all were
/// taken). The panel's ranges lie inside the core's, so a refusal means a value the panel
/// should never have held.
export function applyBrush(core, b) {
  // The tip is the project's (the tip picker chooses it), so it is kept as the core has it.
  const results = [
    core.setBrushColor(...hexToRgb(b.color), b.opacity),
    core.setWidthRange(b.minWidth, b.maxWidth),
    core.setBrushStyle({ kind: b.kind, softness: b.softness, spacing: b.spacing, flowRate: b.flowRate,
      jitter: b.jitter, tipId: core.getBrushStyle().tipId, tiltTurns: b.tiltTurns, tiltStretch: b.tiltStretch }),
    core.setPressure(b.pressure, b.gamma),
    core.setPressureOpacity(b.pressureOpacity, b.minOpacity),
    core.setStabiliser(b.stabiliser),
    core.setTolerance(b.tolerance),
    core.setFill(b.fillClosed, ...hexToRgb(b.fillColor), 1),
    core.setEraser(b.eraserMode, b.eraserSize),
  ];
  core.setShowCurveStructure(b.showStructure);
  core.setOversketch(b.oversketch);
  return results.find((r) => !r.ok)?.error ?? '';
}

/// The Brush section's ranges that the size and opacity keys stay within (index.html's sliders).
export const BRUSH_KEY_BOUNDS = Object.freeze({ maxWidth: [0.5, 80, 0.5], minWidth: [0.1, 40] });
const SIZE_STEP = 1.25;

const onStep = (v, step) => Math.round(v / step) * step;

/// `[` / `]`: the brush's Max width a step of 1.25x smaller (-1) or larger (+1), on the slider's
/// half-pixel steps (always at least one of them), and Min width in proportion; the changes to
/// merge, or null when the size is at its bound already.
export function stepBrushSize(brush, direction) {
  const [lo, hi, step] = BRUSH_KEY_BOUNDS.maxWidth;
  const from = brush.maxWidth;
  let to = onStep(direction > 0 ? from * SIZE_STEP : from / SIZE_STEP, step);
  if (direction > 0 && to <= from) to = onStep(from, step) + step;
  if (direction < 0 && to >= from) to = onStep(from, step) - step;
  to = Math.min(hi, Math.max(lo, +to.toFixed(2)));
  if (to === from || (direction > 0 ? to < from : to > from)) return null;
  // Kept to hundredths, not the slider's tenths, so the proportion survives going down and up.
  const [minLo, minHi] = BRUSH_KEY_BOUNDS.minWidth;
  const minWidth = Math.min(to, minHi, Math.max(minLo, +(brush.minWidth * (to / from)).toFixed(2)));
  return { maxWidth: to, minWidth };
}

/// `{` / `}`: opacity 10% lower (-1) or higher (+1), onto the tens (25% goes to 20% or 30%),
/// never below 10% by key (the slider goes lower); null when already at the bound.
export function stepBrushOpacity(brush, direction) {
  const tens = brush.opacity * 10;
  const to = direction > 0 ? Math.min(10, Math.floor(tens + 1e-6) + 1) : Math.max(1, Math.ceil(tens - 1e-6) - 1);
  const opacity = to / 10;
  if (direction > 0 ? opacity <= brush.opacity + 1e-9 : opacity >= brush.opacity - 1e-9) return null;
  return { opacity };
}

/// r, g, b in 0..1 -> '#rrggbb'.
export function rgbToHex(r, g, b) {
  const byte = (v) => Math.round(Math.min(1, Math.max(0, Number.isFinite(v) ? v : 0)) * 255).toString(16).padStart(2, '0');
  return `#${byte(r)}${byte(g)}${byte(b)}`;
}
