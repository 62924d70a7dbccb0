// Event-like objects for driving web/src modules without a browser.
let nextTime = 0;

/// A pointer event; `coalesced` and `predicted` are lists of {x, y, pressure, ...} samples.
export function pointer(type, { id = 1, x = 0, y = 0, pressure, buttons = 1, button = 0,
  tiltX = 0, tiltY = 0, coalesced, predicted, time, altKey = false } = {}) {
  const timeStamp = time ?? (nextTime += 4);
  const e = { pointerType: type, pointerId: id, clientX: x, clientY: y, buttons, button,
    pressure: pressure ?? (buttons ? 0.5 : 0), tiltX, tiltY, timeStamp, altKey };
  if (coalesced) e.getCoalescedEvents = () => coalesced.map((s) => pointer(type, { id, buttons, ...s }));
  if (predicted) e.getPredictedEvents = () => predicted.map((s) => pointer(type, { id, buttons, ...s }));
  return e;
}

/// A view that records pans and zooms.
export function recordingView() {
  return {
    pans: [], zooms: [],
    pan(dx, dy) { this.pans.push([dx, dy]); },
    zoomAbout(x, y, f) { this.zooms.push([x, y, f]); },
  };
}

export const at = (e) => ({ x: e.clientX, y: e.clientY });
