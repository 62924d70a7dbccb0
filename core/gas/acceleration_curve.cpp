#include "core/gas/acceleration_curve.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

std::vector<Vec2> polylineOf(const StrokePath& path, std::size_t perSegment) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  out.push_back(path.points.front());
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const Cubic c = path.segment(i);
    for (std::size_t k = 1; k <= perSegment; ++k) out.push_back(c.at(double(k) / double(perSegment)));
  }
  return out;
}

std::vector<double> speedFactorsAlong(const Stroke* curve, double height, std::size_t stations) {
  std::vector<double> r(stations, 1.0);
  if (!curve || stations < 2 || !(height > 0) || !std::isfinite(height)) return r;
  const std::vector<Vec2> pts = polylineOf(curve->path, 16);
  if (pts.size() < 2) return r;
  for (const Vec2& p : pts)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return r;
  const double x0 = pts.front().x, y0 = pts.front().y;
  double reach = x0;  // running maximum of x
  for (const Vec2& p : pts) reach = std::max(reach, p.x);
  const double span = reach - x0;
  if (!(span > 1e-9 * std::max(1.0, std::abs(x0)))) return r;

  // Walk the polyline once: station j reads y where the running maximum first reaches its x.
  std::size_t i = 0;
  double best = x0;
  for (std::size_t j = 0; j < stations; ++j) {
    const double x = x0 + span * double(j) / double(stations - 1);
    while (i + 1 < pts.size() && best < x) {
      ++i;
      best = std::max(best, pts[i].x);
    }
    double y = pts[i].y;
    if (i > 0 && pts[i].x > pts[i - 1].x && pts[i - 1].x < x) {
      const double t = std::clamp((x - pts[i - 1].x) / (pts[i].x - pts[i - 1].x), 0.0, 1.0);
      y = pts[i - 1].y + t * (pts[i].y - pts[i - 1].y);
    }
    r[j] = std::max(kGasSlowest, 1 + (y0 - y) / height);
  }
  return r;
}

}  // namespace ink
