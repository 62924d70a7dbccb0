#pragma once
// The drawn acceleration curve read as a speed profile (dissertation 9.3.1, fig. 9.2; docs/gas.md,
// "Acceleration curve"): x from the curve's first to its last point is the distance travelled
// (0..1 of the path), height above its first point is speed. Drawn by hand, x may wander back:
// it is read as its running maximum, so any curve gives a profile (never refused).
#include <cstddef>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

/// Lowest speed factor a curve can ask for: a particle never stops on its path.
inline constexpr double kGasSlowest = 0.05;

/// r(s) at `stations` evenly spaced distance fractions (first 0, last 1):
/// max(0.05, 1 + (y(first) - y(s)) / height). No curve, a curve without width in x, a height
/// <= 0 or anything not finite: 1 everywhere (constant speed).
std::vector<double> speedFactorsAlong(const Stroke* curve, double height, std::size_t stations);

/// Points along a fitted stroke path, `perSegment` per cubic segment (scene px): the curve as
/// a polyline. Empty for an empty path; one point for a dot.
std::vector<Vec2> polylineOf(const StrokePath& path, std::size_t perSegment);

}  // namespace ink
