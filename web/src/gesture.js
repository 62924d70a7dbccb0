// Two-finger pan and pinch-zoom: the midpoint moves the paper, the finger distance zooms it
// about the midpoint, so the paper stays under the fingers.
export class TwoFingerGesture {
  /// `touches`: Map pointerId -> {x, y} (canvas CSS px) holding at least two fingers.
  constructor(touches) {
    const [a, b] = [...touches.entries()].slice(0, 2);
    this.ids = [a[0], b[0]];
    this.points = new Map([[a[0], { ...a[1] }], [b[0], { ...b[1] }]]);
  }

  /// Moves finger `id` to `p` and applies the change to `view` (pan(dx,dy), zoomAbout(x,y,f)).
  move(id, p, view) {
    if (!this.points.has(id)) return;
    const before = this.#shape();
    this.points.set(id, { x: p.x, y: p.y });
    const after = this.#shape();
    view.pan(after.cx - before.cx, after.cy - before.cy);
    if (before.dist > 1 && after.dist > 1) view.zoomAbout(after.cx, after.cy, after.dist / before.dist);
  }

  #shape() {
    const [a, b] = this.ids.map((i) => this.points.get(i));
    return { cx: (a.x + b.x) / 2, cy: (a.y + b.y) / 2, dist: Math.hypot(a.x - b.x, a.y - b.y) };
  }
}
