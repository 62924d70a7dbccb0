// Decides what each pointer event means (draw, pan/zoom, or nothing) and queues drawing samples
// as core records. Pure: takes event-like objects, so node tests drive it with fakes.
//
// Rules: one drawing pointer at a time; a pen cancels a touch stroke and, while it is down,
// every touch is ignored (palm rejection); one finger draws, a second finger cancels that
// stroke and turns both into a pan/pinch gesture; the middle mouse button, or any button with
// the space bar held, pans; a pen or mouse drag with R held (or Shift+Space) turns the paper.
// Pen mode (tldraw, Excalidraw): touch never draws, one finger pans;
// it switches on by itself the first time a pen is seen (any pen event, hovering too), which
// cancels a touch stroke in progress, so a palm that landed before the pen leaves nothing.
import { Device, deviceOf, FLAG_ERASER_END, FLAG_PLAIN_STROKE, Phase, RecordQueue } from './records.js';
import { TwoFingerGesture } from './gesture.js';

const ERASER_BUTTONS = 32;  // Pointer Events: the pen's eraser end or barrel eraser button
const MIDDLE_BUTTONS = 4;

export class PointerRouter {
  /// `view` receives pan(dxCss, dyCss), zoomAbout(xCss, yCss, factor), rotateAbout(xCss, yCss,
  /// degrees) and turnDrag(from, to). `penMode` and `penSeen` as the browser remembers them:
  /// once a pen was seen, pen mode is the animator's to switch and never switches on by itself again.
  constructor(view, { penMode = false, penSeen = false } = {}) {
    this.view = view;
    this.queue = new RecordQueue();
    this.stroke = null;     // { id, device, flags } of the pointer drawing now
    this.penDown = new Set();
    this.touches = new Map();  // touch pointerId -> {x, y}
    this.gesture = null;    // TwoFingerGesture while two fingers pan/zoom
    this.touchLocked = false;  // after a gesture, fingers do nothing until all are lifted
    this.pan = null;        // { id, x, y } for middle-button / space drags
    this.spaceHeld = false;
    this.rotateHeld = false;  // the R key
    this.penMode = Boolean(penMode);
    this.penSeen = Boolean(penSeen);
    this.onPenModeChanged = () => {};  // (on) when the first pen seen switches pen mode on
    this.onStrokeEnd = () => {};       // ({device, flags}) when a stroke ends with its pointer lifted
  }

  /// Switches pen mode; switching it on cancels a touch stroke in progress (its finger does
  /// nothing more until lifted).
  setPenMode(on) {
    this.penMode = Boolean(on);
    if (!this.penMode || this.stroke?.device !== Device.Touch) return;
    this.#cancelStroke({});
    this.touchLocked = true;
  }

  /// `at(e)` maps an event to canvas CSS px {x, y}.
  down(e, at) {
    const p = at(e);
    this.#notice(e);
    if (e.pointerType === 'pen') {
      this.penDown.add(e.pointerId);
      if (this.stroke && this.stroke.device === Device.Touch) this.#cancelStroke(e);
      if (this.pan && this.touches.has(this.pan.id)) this.pan = null;  // a palm panning stops
      this.touches.clear();
      this.gesture = null;
    }
    if (e.pointerType !== 'touch' && (this.rotateHeld || (this.spaceHeld && e.shiftKey))) {
      this.pan = { id: e.pointerId, x: p.x, y: p.y, rotate: true };
      return 'rotate';
    }
    if (e.pointerType === 'touch') return this.#touchDown(e, p);
    if (e.pointerType === 'mouse' && ((e.buttons & MIDDLE_BUTTONS) || this.spaceHeld)) {
      this.pan = { id: e.pointerId, x: p.x, y: p.y };
      return 'pan';
    }
    return this.#startStroke(e, p);
  }

  move(e, at) {
    this.#notice(e);
    if (this.pan && this.pan.id === e.pointerId) {
      const p = at(e);
      if (this.touches.has(e.pointerId)) this.touches.set(e.pointerId, p);
      if (this.pan.rotate) this.view.turnDrag(this.pan, p);
      else this.view.pan(p.x - this.pan.x, p.y - this.pan.y);
      this.pan.x = p.x; this.pan.y = p.y;
      return this.pan.rotate ? 'rotate' : 'pan';
    }
    if (e.pointerType === 'touch' && this.touches.has(e.pointerId)) {
      this.touches.set(e.pointerId, at(e));
      if (this.gesture) {
        this.gesture.move(e.pointerId, at(e), this.view);
        return 'gesture';
      }
    }
    if (!this.stroke || this.stroke.id !== e.pointerId) return 'ignored';
    const samples = typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [];
    this.queue.dropTrailingPredictions();
    for (const s of samples.length > 0 ? samples : [e]) this.#record(Phase.Move, s, at(s));
    const predicted = typeof e.getPredictedEvents === 'function' ? e.getPredictedEvents() : [];
    for (const s of predicted) this.#record(Phase.Predicted, s, at(s));
    return 'draw';
  }

  up(e, at) { return this.#end(e, at, Phase.Up); }
  cancel(e, at) { return this.#end(e, at, Phase.Cancel); }

  /// The records queued since the last call (see RecordQueue.take).
  take() { return this.queue.take(); }

  get drawing() { return this.stroke !== null; }

  #touchDown(e, p) {
    if (this.penDown.size > 0) return 'ignored';  // palm rejection
    this.touches.set(e.pointerId, p);
    if (this.touchLocked) return 'ignored';
    if (this.touches.size === 1 && this.penMode) {
      this.pan = { id: e.pointerId, x: p.x, y: p.y };  // pen mode: one finger pans
      return 'pan';
    }
    if (this.touches.size === 1) return this.#startStroke(e, p);
    if (this.pan && this.touches.has(this.pan.id)) this.pan = null;  // two fingers: the gesture takes over
    if (this.touches.size === 2 && !this.gesture) {
      if (this.stroke && this.stroke.device === Device.Touch) this.#cancelStroke(e);
      this.gesture = new TwoFingerGesture(this.touches);
      this.touchLocked = true;
      return 'gesture';
    }
    return 'ignored';
  }

  #startStroke(e, p) {
    if (this.stroke) return 'ignored';
    const flags = (e.pointerType === 'pen' && ((e.buttons & ERASER_BUTTONS) || e.button === 5)
      ? FLAG_ERASER_END : 0) | (e.altKey ? FLAG_PLAIN_STROKE : 0);
    this.stroke = { id: e.pointerId, device: deviceOf(e.pointerType), flags };
    this.#record(Phase.Down, e, p);
    return 'draw';
  }

  #end(e, at, phase) {
    this.#notice(e);
    if (e.pointerType === 'pen') this.penDown.delete(e.pointerId);
    if (e.pointerType === 'touch') {
      this.touches.delete(e.pointerId);
      if (this.gesture) this.gesture = this.touches.size >= 2 ? new TwoFingerGesture(this.touches) : null;
      if (this.touches.size === 0) this.touchLocked = false;
    }
    if (this.pan && this.pan.id === e.pointerId) { this.pan = null; return 'pan'; }
    if (!this.stroke || this.stroke.id !== e.pointerId) return 'ignored';
    this.queue.dropTrailingPredictions();
    this.#record(phase, e, at(e));
    const ended = this.stroke;
    this.stroke = null;
    if (phase === Phase.Up) this.onStrokeEnd({ device: ended.device, flags: ended.flags });
    return 'draw';
  }

  /// The first pen ever seen switches pen mode on; a finger drawing then is cancelled and does
  /// nothing more until lifted.
  #notice(e) {
    if (e.pointerType !== 'pen' || this.penSeen) return;
    this.penSeen = true;
    if (this.stroke?.device === Device.Touch) {
      this.#cancelStroke(e);
      this.touchLocked = true;
    }
    this.penMode = true;
    this.onPenModeChanged(true);
  }

  #cancelStroke(e) {
    this.queue.dropTrailingPredictions();
    const s = this.stroke;
    this.queue.push(Phase.Cancel, s.device, s.flags, 0, 0, 0, 0, 0, e.timeStamp ?? 0);
    this.stroke = null;
  }

  #record(phase, s, p) {
    const st = this.stroke;
    const pressure = st.device === Device.Pen ? (s.pressure ?? 0) : 0.5;
    this.queue.push(phase, st.device, st.flags, p.x, p.y, pressure,
      s.tiltX ?? 0, s.tiltY ?? 0, s.timeStamp ?? 0);
  }
}
