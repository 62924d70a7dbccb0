#include "core/editor/stroke_transform.hpp"

#include "core/stroke/pen_lean.hpp"

namespace ink {

Stroke transformed(const Stroke& s, const Affine& m) {
  Stroke out = s;
  for (Vec2& p : out.path.points) p = m(p);
  float k = float(m.widthScale());
  for (float& w : out.path.widths) w *= k;
  for (Sample& x : out.samples) {
    Vec2 p = m(Vec2{x.x, x.y});
    x.x = p.x, x.y = p.y;
    // The pen leaned the same way relative to the drawing: its tilt turns with it.
    if (x.tiltX != 0 || x.tiltY != 0)
      tiltOfLean(turnedLean(leanOfTilt(x.tiltX, x.tiltY), m.a, m.b, m.c, m.d), x.tiltX, x.tiltY);
  }
  for (std::size_t i = 0; i + 1 < out.lean.size(); i += 2) {
    Vec2 l = turnedLean({out.lean[i], out.lean[i + 1]}, m.a, m.b, m.c, m.d);
    out.lean[i] = float(l.x), out.lean[i + 1] = float(l.y);
  }
  return out;
}

}  // namespace ink
