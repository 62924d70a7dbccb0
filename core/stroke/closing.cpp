#include "core/stroke/closing.hpp"

#include <cmath>

namespace ink {

bool endsMeet(const std::vector<Sample>& samples, double closeDistance) {
  if (!(closeDistance > 0) || !std::isfinite(closeDistance)) return false;
  const Sample* first = nullptr;
  const Sample* prev = nullptr;
  double arc = 0;
  for (const Sample& s : samples) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) continue;
    if (!first) first = &s;
    if (prev) arc += std::hypot(s.x - prev->x, s.y - prev->y);
    prev = &s;
  }
  if (!first) return false;
  double gap = std::hypot(prev->x - first->x, prev->y - first->y);
  return gap <= closeDistance && arc > 4.0 * closeDistance;
}

void closePath(StrokePath& path) {
  if (path.segmentCount() == 0) return;
  Vec2 shift = path.points.front() - path.points.back();
  path.points.back() += shift;
  path.points[path.points.size() - 2] += shift;
  path.points.back() = path.points.front();
}

}  // namespace ink
