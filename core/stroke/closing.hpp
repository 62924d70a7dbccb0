#pragma once
// Closed strokes: a stroke closes (and may then be filled) only when it means a loop. Two tests,
// both needed:
// - its end comes back within `closeDistance` (scene px) of its start: the pen tool passes the
//   larger of 6 CSS px on screen and the stroke's width at its ends, so a gap the pen left on
//   purpose (a C with an 8 px gap) stays open while ends whose ink touches close;
// - it turned about a point: the total signed turning of its direction is at least 270 degrees.
//   Signed turning telescopes (it is the unwrapped change of direction from the first chord to
//   the last), so hand tremor cancels out; a hairpin (180), a hook or a zig-zag whose end lands
//   near its start stays open, as does a figure eight (it turns left as much as right).
// A stroke no longer than 4 * closeDistance is a dash, never a loop.
#include <vector>

#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink {

/// Total turning a closed stroke needs (degrees).
inline constexpr double kLoopTurningDegrees = 270.0;

/// True if the finished stroke closes by the rules above. Non-finite samples are ignored.
bool endsMeet(const std::vector<Sample>& samples, double closeDistance);

/// Signed turning of the samples' direction in degrees (counter-clockwise in scene axes
/// positive), measured along chords of about `step` scene px so jitter between samples does
/// not count. 0 for fewer than three usable chords.
double turningDegrees(const std::vector<Sample>& samples, double step);

/// Snaps the last point of the path onto the first, carrying the last inner control point along
/// so the final segment keeps its shape; the path stays valid (3n+1 points). A dot or an empty
/// path is left as it is.
void closePath(StrokePath& path);

}  // namespace ink
