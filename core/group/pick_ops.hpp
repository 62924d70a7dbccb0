#pragma once
// Point picks as sets: checked against a drawing, joined, taken apart; and the places they
// name (the picked control points' positions and box).
#include <vector>

#include "core/geom/box.hpp"
#include "core/group/point_selection.hpp"

namespace ink {

/// `pick` with what `drawing` does not hold dropped: curves that are missing or hidden, indices
/// past a curve's points; indices sorted and unique, curves in the drawing's order.
PointPick validPick(const std::vector<Stroke>& drawing, PointPick pick);
/// Every point in a or b (in the drawing's order).
PointPick pickUnion(const std::vector<Stroke>& drawing, const PointPick& a, const PointPick& b);
/// The points of `a` that are not in `b`.
PointPick pickMinus(const PointPick& a, const PointPick& b);
/// Every control point of the visible curves.
PointPick wholePick(const std::vector<Stroke>& drawing);
/// Box of the picked control points (empty when nothing is picked).
Box pickBox(const std::vector<Stroke>& drawing, const PointPick& pick);

}  // namespace ink
