#pragma once
// Common segment structure: the same curve drawn in several extremes may have different segment
// counts (oversketching replaces part of a curve). Before blending, every version is refined to
// the same number of segments with corresponding joints, without changing its shape.
#include <vector>

#include "core/stroke/stroke_path.hpp"

namespace ink {

/// Joint positions of a path as normalised arc length: n + 1 values from 0 to 1 for n segments
/// (a dot or a zero-length path gives its joints evenly spaced).
std::vector<double> jointArcFractions(const StrokePath& path);

/// The path split at the given breakpoints (normalised arc length, ascending, first 0, last 1):
/// the result has breakpoints.size() - 1 segments and traces the same curve with the same widths
/// and opacities, provided the breakpoints include the path's own joints (within ~1e-9, which
/// then reuse that joint exactly), as commonSegments' union does. A dot becomes that many
/// zero-length segments at its point.
StrokePath refineAt(const StrokePath& path, const std::vector<double>& breakpoints);

/// Every version refined to one common structure. Versions with equal segment counts are kept
/// as they are (joints correspond by index); otherwise each is split at the union of all
/// versions' joints by normalised arc length. Widths and opacities missing or mis-sized are
/// filled in (width 1, opacity 1) so that every result has one value per control point. Empty
/// paths stay empty.
std::vector<StrokePath> commonSegments(const std::vector<const StrokePath*>& versions);

}  // namespace ink
