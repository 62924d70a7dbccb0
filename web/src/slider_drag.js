// Dragging a pose slider: the page follows the pointer itself instead of leaving it to the
// browser's range input, so a drag runs end to end even when the panel redraws the slider under
// it (a new extreme's tick, the row rebuilt), and Shift makes it ten times finer from wherever
// the pointer is when Shift goes down, as in Krita's and Blender's sliders.
export const FINE = 10;

/// The value for pointer x on a slider spanning [left, left + width] px over [min, max], given
/// the drag so far: `anchor` {x, value} is where fine mode started (null when coarse).
export function dragValue({ left, width, min, max }, x, anchor) {
  const span = max - min;
  const perPx = width > 0 ? span / width : 0;
  const v = anchor ? anchor.value + (x - anchor.x) * perPx / FINE : min + (x - left) * perPx;
  return Math.min(max, Math.max(min, v));
}

/// Rounds `v` to the slider's step (a step of 'any' or 0 leaves it as it is), measured from min.
export function toStep(v, min, step) {
  if (!(step > 0)) return v;
  const k = Math.round((v - min) / step);
  return +(min + k * step).toFixed(6);
}

/// Makes `input` (a range input) drag by pointer: `set(value)` is called for each move. The
/// listeners live on the window for the drag, so they survive the element being replaced.
export function attachSliderDrag(input, set) {
  input.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || input.disabled) return;
    e.preventDefault();  // no native drag: it would fight this one
    input.focus();
    const r = input.getBoundingClientRect();
    const min = +input.min, max = +input.max, step = +input.step;
    // The thumb's travel is the track minus the thumb, about 16 px in Chromium and Firefox.
    const geometry = { left: r.left + 8, width: Math.max(1, r.width - 16), min, max };
    let anchor = null, last = null;
    const fineStep = step > 0 ? step / FINE : 0;
    const move = (ev) => {
      if (ev.pointerId !== e.pointerId) return;
      if (ev.shiftKey && !anchor) anchor = { x: ev.clientX, value: last ?? +input.value };
      if (!ev.shiftKey && anchor) anchor = null;
      const v = toStep(dragValue(geometry, ev.clientX, anchor), min, anchor ? fineStep : step);
      if (v === last) return;
      last = v;
      set(v, { fine: !!anchor });
    };
    const end = (ev) => {
      if (ev.pointerId !== e.pointerId) return;
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', end);
      window.removeEventListener('pointercancel', end);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', end);
    window.addEventListener('pointercancel', end);
    move(e);
  });
}
