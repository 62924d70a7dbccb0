#pragma once
// Tangent directions of the drawn line at a sample, estimated over a few px of arc (not from
// the neighbouring sample alone, which digitiser noise would tilt).
#include <cstddef>

#include "core/stroke/fit/fit_points.hpp"

namespace ink::fit {

/// The point at arc length `target` along the polyline, looking at most kWindowPoints samples
/// away from i (towards larger i if target >= arc[i]); clipped at the ends of the samples.
Vec2 pointAtArc(const FitPoints& pts, std::size_t i, double target);

/// Unit direction arriving at sample i (from the samples before it).
Vec2 leftTangent(const FitPoints& pts, std::size_t i, double scale);
/// Unit direction leaving sample i (towards the samples after it).
Vec2 rightTangent(const FitPoints& pts, std::size_t i, double scale);
/// Unit direction through sample i, from both sides: the tangent of a smooth join.
Vec2 centralTangent(const FitPoints& pts, std::size_t i, double scale);

}  // namespace ink::fit
