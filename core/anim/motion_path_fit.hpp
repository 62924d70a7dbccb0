#pragma once
// A drawn arc of motion fitted as any stroke is: the pen's points through the online fitter
// (core/stroke/online_fitter.hpp), so the path is as smooth and as close to the hand as a line.
#include <vector>

#include "core/base/result.hpp"
#include "core/geom/vec2.hpp"

namespace ink {

/// The cubic Bézier control points (3n + 1, scene px) fitted to `drawn` within `tolerance`
/// scene px; refused (with why) for fewer than two distinct finite points, for non-finite or
/// absurd ones, or for more than kMaxMotionPathPoints.
Result<std::vector<Vec2>> fitMotionCurve(const std::vector<Vec2>& drawn, double tolerance);

}  // namespace ink
