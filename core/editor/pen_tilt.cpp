#include "core/editor/pen_tilt.hpp"

#include <cmath>
#include <numbers>

namespace ink {

namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
}

Tilt tiltInScene(Tilt screen, const ViewTurn& turn) {
  if (turn.s == 0 && turn.c == 1) return screen;
  // The pen as a vector (x, y, z) with z out of the screen: tan(tiltX) = x / z and
  // tan(tiltY) = y / z. A pen lying flat (a tilt of +-90) has z = 0 and leans along the axes at
  // 90 (both: the diagonal).
  const bool flatX = std::abs(screen.x) >= 90, flatY = std::abs(screen.y) >= 90;
  Vec2 lean;
  double z = 1;
  if (flatX || flatY) {
    z = 0;
    lean = {flatX ? std::copysign(1.0, screen.x) : 0.0, flatY ? std::copysign(1.0, screen.y) : 0.0};
  } else {
    lean = {std::tan(screen.x / kDegrees), std::tan(screen.y / kDegrees)};
  }
  const Vec2 inScene = turn.undo(lean);
  // Rounding can leave a lean of 1e-17 on a flat pen's other axis: that is no lean.
  auto angle = [z](double along) { return std::abs(along) < 1e-12 ? 0.0 : std::atan2(along, z) * kDegrees; };
  return {float(angle(inScene.x)), float(angle(inScene.y))};
}

}  // namespace ink
