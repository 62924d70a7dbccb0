// The canvas output frames are drawn on: off the page's layout (hidden), its own WebGL2 context
// (with alpha, for transparent backgrounds), sized by the core to the camera's output.
export const OUTPUT_CANVAS_ID = 'ink-output';

export function outputCanvas() {
  let c = document.getElementById(OUTPUT_CANVAS_ID);
  if (!c) {
    c = document.createElement('canvas');
    c.id = OUTPUT_CANVAS_ID;
    c.hidden = true;
    c.dataset.testid = 'output-canvas';
    document.body.append(c);
  }
  return c;
}

/// Draws output frame `frame`; throws an ExportError with the core's reason when refused.
export function renderOutputFrame(core, frame) {
  const canvas = outputCanvas();
  const r = core.renderOutput(`#${OUTPUT_CANVAS_ID}`, frame);
  if (!r.ok) throw new ExportError(r.error);
  return canvas;
}

/// What the animator is told when an export cannot go on (not a bug: a message).
export class ExportError extends Error {}
/// The animator pressed Cancel.
export class ExportCancelled extends Error {
  constructor() { super('export cancelled'); }
}

export function canvasBlob(canvas, type) {
  return new Promise((resolve, reject) => canvas.toBlob(
    (b) => (b ? resolve(b) : reject(new ExportError(`the browser could not encode ${type}`))), type));
}

/// The frame's pixels, straight RGBA (for encoders that take pixels, such as GIF).
export function canvasPixels(canvas) {
  const copy = canvasPixels.scratch ??= document.createElement('canvas');
  if (copy.width !== canvas.width || copy.height !== canvas.height) {
    copy.width = canvas.width;
    copy.height = canvas.height;
  }
  const ctx = copy.getContext('2d', { willReadFrequently: true });
  ctx.clearRect(0, 0, copy.width, copy.height);
  ctx.drawImage(canvas, 0, 0);
  return ctx.getImageData(0, 0, copy.width, copy.height).data;
}
