#include "core/render/device_transform.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/view_transform.hpp"

namespace ink {

ClipTransform clipTransform(const View& v, int w, int h) {
  const double dpr = v.devicePixelRatio > 0 ? v.devicePixelRatio : 1.0;
  const double zoom = zoomOf(v);
  const ViewTurn t = turnOf(v);
  // device = (R * scene * zoom + pan) * dpr; clip = (2 device.x / w - 1, 1 - 2 device.y / h).
  const double sx = 2.0 * zoom * dpr / w, sy = -2.0 * zoom * dpr / h;
  return {{float(sx * t.c), float(sy * t.s), float(-sx * t.s), float(sy * t.c)},
          {float(2.0 * v.panX * dpr / w - 1.0), float(1.0 - 2.0 * v.panY * dpr / h)},
          zoom * dpr};
}

std::optional<ScissorBox> scissorOf(const float lo[2], const float hi[2], const View& v, int w, int h, double scale) {
  const double dpr = v.devicePixelRatio > 0 ? v.devicePixelRatio : 1.0;
  const ScreenBox s = screenBoundsOf(lo, hi, v, dpr * scale);
  const double x0 = std::floor(s.x0) - 1, x1 = std::ceil(s.x1) + 1;
  const double y0 = std::floor(s.y0) - 1, y1 = std::ceil(s.y1) + 1;
  const double cx0 = std::max(0.0, x0), cx1 = std::min(double(w), x1);
  const double cy0 = std::max(0.0, y0), cy1 = std::min(double(h), y1);
  if (!(cx1 > cx0 && cy1 > cy0)) return std::nullopt;
  // GL's rows count from the bottom.
  return ScissorBox{int(cx0), int(double(h) - cy1), int(cx1 - cx0), int(cy1 - cy0)};
}

}  // namespace ink
