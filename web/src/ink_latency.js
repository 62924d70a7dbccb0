// How long the pen's samples wait for their ink. For every drawing sample a frame takes (its time
// as the browser stamped the pointer event), the frame's start (when the page began it), the
// frame drawn (the page's work done: the core's pointer batch and frame, the GL calls, the
// panels), of that work the page's own computing (the core's, measured in C++, and the panels':
// the rest is issuing GL calls, which waits when the GPU process is behind) and the frame shown
// (a task queued at the end of the frame runs once the browser's rendering update has committed
// it: an upper bound). Kept for the last `capacity` samples; window.inkbetween.inkLatency()
// reads the figures (docs/automation.md).
import { Field, Phase, RECORD_SIZE } from './records.js';

const COLUMNS = 6;  // sample time, frame started, frame drawn, frame shown, frame number, computing
const [SAMPLE, STARTED, DRAWN, SHOWN, FRAME, COMPUTING] = [0, 1, 2, 3, 4, 5];

export class InkLatency {
  constructor(capacity = 20000, later = (f) => setTimeout(f, 0)) {
    this.capacity = capacity;
    this.later = later;
    this.rows = new Float64Array(capacity * COLUMNS);
    this.recorded = 0;  // samples recorded so far; the row of sample k is k % capacity
    this.frames = 0;
    this.open = null;   // {from, to} rows of the frame being drawn
  }

  /// A frame started at `startedAt` took `batch` (the records handed to the core, as
  /// RecordQueue.take gives them). Predictions and cancels are not ink the pen put down.
  taken(batch, startedAt) {
    const from = this.recorded;
    for (let i = 0; i < batch.count; i++) {
      const phase = batch.data[i * RECORD_SIZE + Field.Phase];
      if (phase !== Phase.Down && phase !== Phase.Move && phase !== Phase.Up) continue;
      const o = (this.recorded % this.capacity) * COLUMNS;
      this.rows[o + SAMPLE] = batch.data[i * RECORD_SIZE + Field.TimeMs];
      this.rows[o + STARTED] = startedAt;
      this.rows[o + DRAWN] = NaN;
      this.rows[o + SHOWN] = NaN;
      this.rows[o + FRAME] = this.frames;
      this.recorded++;
    }
    this.open = this.recorded > from ? { from, to: this.recorded } : null;
  }

  /// The frame that took the last batch is drawn (now, `drawnAt`), `computingMs` of it the core's
  /// and the panels' own work; it is shown once the browser has run its rendering update.
  drawn(drawnAt, computingMs = NaN) {
    const open = this.open;
    this.open = null;
    if (!open) return;
    this.frames++;
    this.#fill(open, DRAWN, drawnAt);
    this.#fill(open, COMPUTING, computingMs);
    this.later(() => this.#fill(open, SHOWN, performance.now()));
  }

  /// Forgets every sample recorded so far.
  clear() { this.recorded = 0; this.frames = 0; this.open = null; }

  /// Percentiles (ms) of the samples shown so far: `shown` from each sample to its frame shown,
  /// `newest` the same for the newest sample of each frame (the pointer event the browser
  /// dispatched, whose coalesced samples came before it), `wait` from each sample to its frame's
  /// start (the wait for the display's next frame), `work` per frame from its start to drawn
  /// (the page's work), `computing` per frame the core's and the panels' part of it, `present`
  /// per frame from drawn to shown (the browser's rendering update).
  figures() {
    const n = Math.min(this.recorded, this.capacity);
    const shown = [], wait = [], work = [], computing = [], present = [], newest = [];
    let frame = -1;
    for (let k = this.recorded - n; k < this.recorded; k++) {
      const o = (k % this.capacity) * COLUMNS;
      const r = this.rows;
      if (Number.isNaN(r[o + SHOWN])) continue;
      shown.push(r[o + SHOWN] - r[o + SAMPLE]);
      wait.push(r[o + STARTED] - r[o + SAMPLE]);
      if (r[o + FRAME] !== frame) {
        frame = r[o + FRAME];
        work.push(r[o + DRAWN] - r[o + STARTED]);
        if (!Number.isNaN(r[o + COMPUTING])) computing.push(r[o + COMPUTING]);
        present.push(r[o + SHOWN] - r[o + DRAWN]);
        newest.push(r[o + SHOWN] - r[o + SAMPLE]);
      } else {
        newest[newest.length - 1] = Math.min(newest.at(-1), r[o + SHOWN] - r[o + SAMPLE]);
      }
    }
    return { samples: shown.length, frames: work.length, shown: spread(shown), newest: spread(newest),
      wait: spread(wait), work: spread(work), computing: spread(computing), present: spread(present) };
  }

  #fill({ from, to }, column, t) {
    // Rows written over by later samples (the frame is older than `capacity` samples) stay theirs.
    for (let k = Math.max(from, this.recorded - this.capacity); k < to; k++) this.rows[(k % this.capacity) * COLUMNS + column] = t;
  }
}

/// {p50, p95, p99, max} of `values` (nearest rank), all 0 when there are none.
export function spread(values) {
  if (!values.length) return { p50: 0, p95: 0, p99: 0, max: 0 };
  const s = Float64Array.from(values).sort();
  const at = (q) => s[Math.min(s.length - 1, Math.ceil(q * s.length) - 1)];
  return { p50: at(0.5), p95: at(0.95), p99: at(0.99), max: s[s.length - 1] };
}
