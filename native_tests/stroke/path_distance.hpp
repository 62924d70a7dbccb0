#pragma once
// Test helpers: the true distance from a point to a fitted path (nearest point on any segment).
#include <algorithm>
#include <limits>
#include <vector>

#include "core/stroke/online_fitter.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink::test {

// Nearest point on one segment by a scan and golden-section refinement: the check on
// Cubic::nearestT, whose Newton search can settle in a far local minimum on a tiny or folded
// segment and so report a sample further from the curve than it is.
inline double scannedDistance(const Cubic& c, Vec2 q) {
  constexpr int kScan = 64;
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kScan; ++k) {
    double d = glm::distance(c.at(double(k) / kScan), q);
    if (d < bestD) bestD = d, best = k;
  }
  double lo = double(std::max(0, best - 1)) / kScan, hi = double(std::min(kScan, best + 1)) / kScan;
  const double g = 0.6180339887498949;
  for (int it = 0; it < 60; ++it) {
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (glm::distance(c.at(a), q) < glm::distance(c.at(b), q)) hi = b; else lo = a;
  }
  return std::min(bestD, glm::distance(c.at(0.5 * (lo + hi)), q));
}

inline double distanceToPath(const StrokePath& path, Vec2 q) {
  if (path.segmentCount() == 0)
    return path.points.empty() ? std::numeric_limits<double>::infinity()
                               : glm::distance(path.points[0], q);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    Cubic c = path.segment(i);
    best = std::min(best, glm::distance(c.at(c.nearestT(q)), q));
  }
  // Only segments whose control points' box comes closer than that can hold a nearer point.
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    Cubic c = path.segment(i);
    Vec2 lo = c.p[0], hi = c.p[0];
    for (const Vec2& p : c.p) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (glm::distance(glm::clamp(q, lo, hi), q) < best) best = std::min(best, scannedDistance(c, q));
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
