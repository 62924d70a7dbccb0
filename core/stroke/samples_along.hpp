#pragma once
// Raw samples carried onto another path: a stroke made by the computer (an in-between made an
// extreme) keeps the pen's samples of the drawing it came from, moved onto its own curve, so a
// later oversketch or partial erase refits from the curve as it now looks.
#include <vector>

#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink {

/// `drawn` with each sample moved to the point of `path` at the same fraction of arc length as
/// the sample had along `drawn` (pressure, tilt and time kept). Empty when either is empty.
std::vector<Sample> samplesAlong(const std::vector<Sample>& drawn, const StrokePath& path);

}  // namespace ink
