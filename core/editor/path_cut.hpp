#pragma once
// Cutting a path between two positions u0 < u1 (seg + t, see PathHit), with Cubic::split for
// the points and the same de Casteljau split for widths and opacities, so a piece traces
// exactly the part of the curve it came from.
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

StrokePath subPath(const StrokePath& path, double u0, double u1);

/// Position on the path of every sample, non-decreasing along the stroke (samples are in
/// drawing order, so each one is searched for near where the previous one was found).
std::vector<double> samplePositions(const StrokePath& path, const std::vector<Sample>& samples);

}  // namespace ink
