// Two-finger pan, pinch-zoom and rotate: the midpoint moves the paper, the finger distance
// zooms it about the midpoint and the turn of the line between the fingers turns it about the
// midpoint, so the paper stays under the fingers. The turn waits for a small dead zone, so a
// pinch does not wobble the paper's angle; past it the paper follows the fingers' turn.
import { angleAround } from './view.js';

/// Degrees the fingers must turn together before the paper turns.
export const ROTATE_DEAD_ZONE = 8;

export class TwoFingerGesture {
  /// `touches`: Map pointerId -> {x, y} (canvas CSS px) holding at least two fingers.
  constructor(touches) {
    const [a, b] = [...touches.entries()].slice(0, 2);
    this.ids = [a[0], b[0]];
    this.points = new Map([[a[0], { ...a[1] }], [b[0], { ...b[1] }]]);
    this.turned = 0;        // degrees the fingers turned while inside the dead zone
    this.rotating = false;  // past the dead zone: the paper turns with the fingers
  }

  /// Moves finger `id` to `p` and applies the change to `view` (pan(dx, dy), zoomAbout(x, y, f),
  /// rotateAbout(x, y, degrees)).
  move(id, p, view) {
    if (!this.points.has(id)) return;
    const before = this.#shape();
    this.points.set(id, { x: p.x, y: p.y });
    const after = this.#shape();
    view.pan(after.cx - before.cx, after.cy - before.cy);
    if (before.dist > 1 && after.dist > 1) {
      view.zoomAbout(after.cx, after.cy, after.dist / before.dist);
      // The turn of the finger-to-finger line (its angle about its own midpoint).
      const turn = angleAround(0, 0, before.d, after.d);
      if (!this.rotating) {
        this.turned += turn;
        this.rotating = Math.abs(this.turned) > ROTATE_DEAD_ZONE;
      } else if (turn !== 0 && view.rotateAbout) {
        view.rotateAbout(after.cx, after.cy, turn);
      }
    }
  }

  #shape() {
    const [a, b] = this.ids.map((i) => this.points.get(i));
    return { cx: (a.x + b.x) / 2, cy: (a.y + b.y) / 2, dist: Math.hypot(a.x - b.x, a.y - b.y),
      d: { x: b.x - a.x, y: b.y - a.y } };
  }
}
