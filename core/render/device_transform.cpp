#include "core/render/device_transform.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

ClipTransform clipTransform(const View& v, int w, int h) {
  const double dpr = v.devicePixelRatio > 0 ? v.devicePixelRatio : 1.0;
  const double zoom = v.zoom > 0 ? v.zoom : 1.0;
  return {{float(2.0 * zoom * dpr / w), float(-2.0 * zoom * dpr / h)},
          {float(2.0 * v.panX * dpr / w - 1.0), float(1.0 - 2.0 * v.panY * dpr / h)},
          zoom * dpr};
}

std::optional<ScissorBox> scissorOf(const float lo[2], const float hi[2], const View& v, int w, int h, double scale) {
  const double k = v.zoom * v.devicePixelRatio * scale, dx = v.panX * v.devicePixelRatio * scale,
               dy = v.panY * v.devicePixelRatio * scale;
  const double x0 = std::floor(lo[0] * k + dx) - 1, x1 = std::ceil(hi[0] * k + dx) + 1;
  const double y0 = std::floor(lo[1] * k + dy) - 1, y1 = std::ceil(hi[1] * k + dy) + 1;
  const double cx0 = std::max(0.0, x0), cx1 = std::min(double(w), x1);
  const double cy0 = std::max(0.0, y0), cy1 = std::min(double(h), y1);
  if (!(cx1 > cx0 && cy1 > cy0)) return std::nullopt;
  // GL's rows count from the bottom.
  return ScissorBox{int(cx0), int(double(h) - cy1), int(cx1 - cx0), int(cy1 - cy0)};
}

}  // namespace ink
