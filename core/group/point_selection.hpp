#pragma once
// Picking control points: a lasso or a box over the drawing selects every control point inside,
// across all curves; a pick converts to and from the GroupSpans a saved group keeps.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/group/point_group.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Control points of one curve, as indices into its path.points (ascending, no repeats).
struct PickedPoints {
  std::string curveId;
  std::vector<std::uint32_t> indices;
  bool operator==(const PickedPoints&) const = default;
};
/// A pick across a drawing, in the drawing's order of curves; curves with no point are absent.
using PointPick = std::vector<PickedPoints>;

/// Every control point of the visible curves of `drawing` inside the closed polygon `lasso`
/// (even-odd; scene px). Fewer than three points or zero area pick nothing.
PointPick pickInLasso(const std::vector<Stroke>& drawing, std::span<const Vec2> lasso);
/// Every control point of the visible curves inside the box spanned by corners a and b.
PointPick pickInBox(const std::vector<Stroke>& drawing, Vec2 a, Vec2 b);

/// Where each control point of `path` lies along it, as a fraction of arc length (see
/// GroupSpan), one per point.
std::vector<double> placesAlong(const StrokePath& path);
/// The spans that hold exactly the picked points (runs of consecutive picked points become one
/// span from the first to the last place).
std::vector<GroupSpan> spansOf(const std::vector<Stroke>& drawing, const PointPick& pick);
/// The control points of `drawing` that `spans` hold (curves missing from the drawing are
/// skipped: a group restores in whatever extreme has its curves).
PointPick pickOf(const std::vector<Stroke>& drawing, const std::vector<GroupSpan>& spans);
/// Total number of picked points.
std::size_t pointCount(const PointPick& pick);

}  // namespace ink
