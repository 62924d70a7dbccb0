#pragma once
// The fitted shape of a stroke: a chain of cubic segments with a width and an opacity at
// every control point.
#include <cstddef>
#include <vector>

#include "core/geom/cubic.hpp"

namespace ink {

/// n segments share their end points, so `points` holds 3n+1 control points (scene px), and
/// `widths` (full width, scene px) and `alphas` (opacity multiplier 0..1) one value per control
/// point. Segment i is points[3i..3i+3]. A single point (n = 0) is a dot.
struct StrokePath {
  std::vector<Vec2> points;
  std::vector<float> widths;
  std::vector<float> alphas;

  std::size_t segmentCount() const { return points.empty() ? 0 : (points.size() - 1) / 3; }
  Cubic segment(std::size_t i) const { return {{points[3 * i], points[3 * i + 1], points[3 * i + 2], points[3 * i + 3]}}; }
  /// Width and opacity at parameter t of segment i, from the control-point values.
  float widthAt(std::size_t i, double t) const;
  float alphaAt(std::size_t i, double t) const;
  bool empty() const { return points.empty(); }
  /// Appends segment c (its first point must equal the current last point, unless empty).
  void append(const Cubic& c, const float w[4], const float a[4]);
  bool operator==(const StrokePath&) const = default;
};

}  // namespace ink
