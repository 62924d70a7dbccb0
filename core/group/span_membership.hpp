#pragma once
// Which control points of one curve a group's spans hold, given the points' places along it:
// the rule pickOf applies, shared with posing (which measures each curve's places once for
// all its groups).
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/group/point_group.hpp"

namespace ink {

/// A place within this of a span (fraction of arc length) is inside it: room for the rounding
/// of a recomputed place (another platform, a file) and far below any gap between two distinct
/// control points of a drawn curve (a 1 px handle on a 1 km stroke is 3e-7 away).
inline constexpr double kPlaceTolerance = 1e-9;

/// Marks in `held` (one flag per place) the points of curve `curveId` that `spans` hold; a span
/// holding none of them (a re-fitted curve with no point left inside a narrow span) holds the
/// point nearest its middle. Spans of other curves, or not finite, are ignored. True when any
/// span named the curve.
bool markHeld(std::string_view curveId, const std::vector<double>& places, const std::vector<GroupSpan>& spans,
              std::vector<bool>& held);

/// True when one of `spans` names the curve.
bool namesCurve(std::string_view curveId, const std::vector<GroupSpan>& spans);

}  // namespace ink
