#pragma once
// Adaptive flattening of a stroke's centre line into a polyline carrying width and opacity,
// fine enough that both the centre line and the outline stay within a tolerance.
#include <cstdint>
#include <vector>

#include "core/stroke/stroke_path.hpp"

namespace ink {

struct FlatPoint {
  Vec2 at;               // scene px, on the centre line
  float halfWidth;       // scene px, >= 0
  float alpha;           // opacity multiplier 0..1
  std::uint32_t segment; // which cubic of the path, and where on it
  float t;
};

/// Steps (chords) for one cubic so that (a) the chords stay within `toleranceScene` of the
/// curve (Wang's formula, uniform in t), (b) the half-width is linear within tolerance, and
/// (c) the outline at the widest half-width `maxHalfWidth` turns little enough per chord.
int flattenSteps(const Cubic& c, const float widths[4], double toleranceScene);

/// Flattens the whole path (n >= 1 segments) into `out` (cleared first). Non-finite control
/// points are skipped, consecutive coincident points merged; widths and alphas are clamped.
/// A path of one point, or one whose points all coincide, yields a single point.
void flattenPath(const StrokePath& path, double toleranceScene, std::vector<FlatPoint>& out);

}  // namespace ink
