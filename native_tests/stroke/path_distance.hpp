#pragma once
// Test helpers: the true distance from a point to a fitted path (nearest point on any segment).
#include <algorithm>
#include <limits>
#include <vector>

#include "core/stroke/online_fitter.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink::test {

inline double distanceToPath(const StrokePath& path, Vec2 q) {
  if (path.segmentCount() == 0)
    return path.points.empty() ? std::numeric_limits<double>::infinity()
                               : glm::distance(path.points[0], q);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    Cubic c = path.segment(i);
    best = std::min(best, glm::distance(c.at(c.nearestT(q)), q));
  }
  return best;
}

/// Largest distance from any sample to the path.
inline double worstDistance(const StrokePath& path, const std::vector<Sample>& samples) {
  double worst = 0;
  for (const Sample& s : samples) worst = std::max(worst, distanceToPath(path, Vec2{s.x, s.y}));
  return worst;
}

/// Feeds every sample, one add() each, and finishes.
inline OnlineFitter fitOnline(const std::vector<Sample>& samples, FitSettings settings = {},
                              PressureCurve pressure = {}, Device device = Device::Pen) {
  OnlineFitter f(settings, pressure, device);
  for (const Sample& s : samples) f.add(s);
  f.finish();
  return f;
}

}  // namespace ink::test
