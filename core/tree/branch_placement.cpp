#include "core/tree/branch_placement.hpp"

#include <cmath>

namespace ink {

namespace {
// Rotation by the angle taking (0, -1) to the unit direction (dx, dy), about `pivot`, then `to`.
Affine turnOnto(double dx, double dy, Vec2 pivot, Vec2 to, double heightScale) {
  // Columns: where the drawing's x and y axes go. -y goes to (dx, dy), so +y to (-dx, -dy), and
  // +x (right of upright) to (-dy, dx), keeping the turn a rotation.
  Affine m{-dy, -dx * heightScale, dx, -dy * heightScale, {0, 0}};
  m.t = to - m(pivot);
  return m;
}
}  // namespace

Affine alignBranch(Vec2 lowerMid, Vec2 upperMid) {
  const double dx = upperMid.x - lowerMid.x, dy = upperMid.y - lowerMid.y;
  const double n = std::hypot(dx, dy);
  if (!(n > 0) || !std::isfinite(n)) return Affine{};
  // The inverse of turning (0, -1) onto the drawn direction: a rotation's inverse is its transpose.
  const Affine r = turnOnto(dx / n, dy / n, {0, 0}, {0, 0}, 1);
  Affine inv{r.a, r.c, r.b, r.d, {0, 0}};
  inv.t = lowerMid - inv(lowerMid);
  return inv;
}

Affine placeAlignedBranch(Vec2 lowerMid, double height, Vec2 base, Vec2 tip) {
  const double dx = tip.x - base.x, dy = tip.y - base.y;
  const double length = std::hypot(dx, dy);
  if (!(height > 0) || !std::isfinite(length) || !std::isfinite(height)) return turnOnto(0, -1, lowerMid, base, 0);
  if (!(length > 0)) return turnOnto(0, -1, lowerMid, base, 0);
  return turnOnto(dx / length, dy / length, lowerMid, base, length / height);
}

Affine placeFoliage(Vec2 lowerMid, double height, Vec2 base, Vec2 tip) {
  Affine m = placeAlignedBranch(lowerMid, height, base, tip);
  const double length = std::hypot(tip.x - base.x, tip.y - base.y);
  const double s = height > 0 && std::isfinite(length) && std::isfinite(height) ? length / height : 0;
  // The width scales as the height does: the horizontal column times s.
  m.a *= s;
  m.c *= s;
  m.t = {0, 0};
  m.t = base - m(lowerMid);
  return m;
}

}  // namespace ink
