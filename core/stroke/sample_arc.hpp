#pragma once
// How far along the stroke the pen was at each sample, as a fraction of the way it travelled:
// the airbrush's flow ticks and the pen's lean are placed on the curve by it.
#include <vector>

#include "core/stroke/sample.hpp"

namespace ink {

/// Per sample, the distance the pen had travelled (scene px) when it reported it, counting a
/// move only once the pen is more than `still` px from where it last moved from (the move then
/// shared out by time over the samples since): a resting hand's tremor adds no way.
/// Non-decreasing; starts at 0. Positions and times must be finite.
std::vector<double> travelled(const std::vector<Sample>& samples, double still);

/// The same as fractions of the whole way (0..1); all 0 when the pen never moved.
std::vector<double> travelledFractions(const std::vector<Sample>& samples, double still);

}  // namespace ink
