#pragma once
// Closed strokes: a stroke whose end comes back to its start closes (and may then be filled).
#include <vector>

#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink {

/// True if the finished stroke closes: its last sample lies within closeDistance (scene px) of
/// its first, and the line is long enough for that to be a loop rather than a short dash
/// (arc length > 4 * closeDistance). Non-finite samples are ignored.
bool endsMeet(const std::vector<Sample>& samples, double closeDistance);

/// Snaps the last point of the path onto the first, carrying the last inner control point along
/// so the final segment keeps its shape; the path stays valid (3n+1 points). A dot or an empty
/// path is left as it is.
void closePath(StrokePath& path);

}  // namespace ink
