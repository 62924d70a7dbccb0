#pragma once
// A similarity transform of a drawing (scale, rotation, translation), applied to in-betweens
// as they are written so that placing an instance costs no extra pass over its points.
#include "core/geom/vec2.hpp"

namespace ink {

/// q -> origin + [c -s; s c] q for control points, widths × widthScale. The default leaves
/// the drawing untouched (and is skipped, so results are bit-for-bit the untransformed ones).
struct DrawingTransform {
  Vec2 origin{0, 0};
  double c = 1, s = 0;
  float widthScale = 1;
  bool identity = true;

  Vec2 operator()(Vec2 q) const { return origin + Vec2{c * q.x - s * q.y, s * q.x + c * q.y}; }
};

}  // namespace ink
