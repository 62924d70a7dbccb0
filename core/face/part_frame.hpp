#pragma once
// The part-local frame the expression maps work in (docs/faces.md, "Expressions for new
// viewpoints"): the dissertation's per-point matrices scale coordinates, and a scale needs an
// origin. Ours is the centroid of the part's control points in the version's own neutral, with
// the paper's axes (a turn about the vertical axis foreshortens x; a tilt, y), so a mouth that
// slides toward the cheek as the head turns keeps its own coordinates.
#include <span>

#include "core/geom/vec2.hpp"

namespace ink {

struct PartFrame {
  Vec2 origin{0};    // centroid of the part's control points
  Vec2 nearZero{1};  // per axis: below this a local coordinate counts as "near zero" (> 0)
};

/// The frame of a part's control points. nearZero is a fifth of the points' spread on that axis,
/// at least 1/20 of the part's size and 1e-3 px, so a flat part (a straight mouth) still has one.
PartFrame partFrame(std::span<const Vec2> points);

/// The part's own scale per axis from `from` to `to` (the same points in two versions, each in
/// its frame): least squares through the origin, 1 on an axis without spread, within
/// +-kMaxPartScale. What a ratio falls back to near zero.
Vec2 partScale(std::span<const Vec2> from, const PartFrame& fromFrame, std::span<const Vec2> to,
               const PartFrame& toFrame);

inline constexpr double kMaxPartScale = 8;

}  // namespace ink
