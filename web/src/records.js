// Layout of one pointer record, mirroring pointer_record in core/editor/editor.hpp: the page
// sends the core one Float64Array of these per animation frame.
export const RECORD_SIZE = 9;
export const Field = Object.freeze({
  Phase: 0, DeviceKind: 1, Flags: 2, X: 3, Y: 4, Pressure: 5, TiltX: 6, TiltY: 7, TimeMs: 8,
});
export const Phase = Object.freeze({ Down: 0, Move: 1, Up: 2, Cancel: 3, Predicted: 4 });
export const Device = Object.freeze({ Mouse: 0, Pen: 1, Touch: 2 });
export const FLAG_ERASER_END = 1;
export const FLAG_PLAIN_STROKE = 2;  // Alt held at pen-down: a new stroke, no oversketch

/// Device code for a Pointer Events pointerType. Never guessed from the pressure value.
export function deviceOf(pointerType) {
  if (pointerType === 'pen') return Device.Pen;
  if (pointerType === 'touch') return Device.Touch;
  return Device.Mouse;
}

/// A growable queue of records, handed over (and emptied) once per animation frame.
export class RecordQueue {
  constructor(initialRecords = 64) {
    this.data = new Float64Array(initialRecords * RECORD_SIZE);
    this.count = 0;
  }

  push(phase, device, flags, x, y, pressure, tiltX, tiltY, timeMs) {
    if ((this.count + 1) * RECORD_SIZE > this.data.length) {
      const grown = new Float64Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    const o = this.count * RECORD_SIZE;
    const d = this.data;
    d[o] = phase; d[o + 1] = device; d[o + 2] = flags; d[o + 3] = x; d[o + 4] = y;
    d[o + 5] = pressure; d[o + 6] = tiltX; d[o + 7] = tiltY; d[o + 8] = timeMs;
    this.count += 1;
  }

  /// Predictions are valid only until the next real sample: drop the queued ones.
  dropTrailingPredictions() {
    while (this.count > 0 && this.data[(this.count - 1) * RECORD_SIZE] === Phase.Predicted) {
      this.count -= 1;
    }
  }

  /// The queued records as a view (valid until the next push) and their count; empties the queue.
  take() {
    const batch = { data: this.data.subarray(0, this.count * RECORD_SIZE), count: this.count };
    this.count = 0;
    return batch;
  }
}
