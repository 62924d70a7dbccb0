#include "core/render/view_transform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ink {

double normalisedDegrees(double degrees) {
  if (!std::isfinite(degrees)) return 0;
  double d = std::fmod(degrees + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

ViewTurn turnOf(double degrees) {
  const double d = normalisedDegrees(degrees);
  if (d == 0) return {1, 0};
  if (d == 90) return {0, 1};
  if (d == -90) return {0, -1};
  if (d == -180) return {-1, 0};
  const double r = d * std::numbers::pi / 180.0;
  return {std::cos(r), std::sin(r)};
}

ScreenBox screenBoundsOf(const float lo[2], const float hi[2], const View& v, double pxPerCss) {
  ScreenBox b{1e300, 1e300, -1e300, -1e300};
  for (int k = 0; k < 4; ++k) {
    const Vec2 corner{(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1]};
    const Vec2 p = sceneToScreen(corner, v) * pxPerCss;
    b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
    b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

}  // namespace ink
