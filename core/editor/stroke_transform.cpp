#include "core/editor/stroke_transform.hpp"

namespace ink {

Stroke transformed(const Stroke& s, const Affine& m) {
  Stroke out = s;
  for (Vec2& p : out.path.points) p = m(p);
  float k = float(m.widthScale());
  for (float& w : out.path.widths) w *= k;
  for (Sample& x : out.samples) {
    Vec2 p = m(Vec2{x.x, x.y});
    x.x = p.x, x.y = p.y;
  }
  return out;
}

}  // namespace ink
