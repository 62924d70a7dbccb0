#pragma once
// Which control points of one curve a group's spans hold, given the points' places along it:
// the rule pickOf applies, shared with posing (which measures each curve's places once for
// all its groups).
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/group/point_group.hpp"

namespace ink {

/// The least slack (fraction of arc length) a place gets at a span's end (markHeld allows up to a
/// quarter of the gap to the neighbouring points): room for a saved span
/// rounded to 6 decimals (the file's precision, up to 5e-7 off) and for rounding of recomputed
/// places, yet below the gap between two distinct control points of a drawn curve (a handle
/// 1/3 px from its anchor on a 100,000 px stroke is 3.3e-6 away).
inline constexpr double kPlaceTolerance = 1e-6;

/// Marks in `held` (one flag per place) the points of curve `curveId` that `spans` hold; a span
/// holding none of them (a re-fitted curve with no point left inside a narrow span) holds the
/// point nearest its middle. Spans of other curves, or not finite, are ignored. True when any
/// span named the curve.
bool markHeld(std::string_view curveId, const std::vector<double>& places, const std::vector<GroupSpan>& spans,
              std::vector<bool>& held);

/// True when one of `spans` names the curve.
bool namesCurve(std::string_view curveId, const std::vector<GroupSpan>& spans);

}  // namespace ink
