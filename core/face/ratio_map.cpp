#include "core/face/ratio_map.hpp"

#include <cmath>

namespace ink {

DiagonalMap compose(const DiagonalMap& outer, const DiagonalMap& inner) {
  auto axis = [](const AxisMap& o, const AxisMap& i) { return AxisMap{o.scale * i.scale, o.scale * i.shift + o.shift}; };
  return {axis(outer.x, inner.x), axis(outer.y, inner.y)};
}

AxisMap ratioAxisMap(double from, double to, double nearZero, double fallbackScale) {
  double scale;
  if (std::abs(from) >= nearZero) {
    scale = to / from;
  } else {
    const double u = from / nearZero;  // |u| < 1
    scale = from * to / (nearZero * nearZero) + (1 - u * u) * fallbackScale;
  }
  if (!std::isfinite(scale)) scale = fallbackScale;
  return {scale, to - scale * from};
}

DiagonalMap ratioMap(Vec2 from, Vec2 to, Vec2 nearZero, Vec2 fallbackScale) {
  return {ratioAxisMap(from.x, to.x, nearZero.x, fallbackScale.x), ratioAxisMap(from.y, to.y, nearZero.y, fallbackScale.y)};
}

}  // namespace ink
