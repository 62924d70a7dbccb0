#pragma once
// The two side curves of a drawn branch, as DrawBranch's width and connection steps see them
// (dissertation 8.4.2): each a cubic Bézier control polygon (points 0, 3, 6, ... on the curve,
// the first at the branch's foot, the last at its top), in picture px.
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

struct BranchSides {
  std::vector<Vec2> left, right;  // control points, foot first
  Vec2 lowerLeft() const { return left.front(); }
  Vec2 upperLeft() const { return left.back(); }
  Vec2 lowerRight() const { return right.front(); }
  Vec2 upperRight() const { return right.back(); }
  bool operator==(const BranchSides&) const = default;
};

/// Flattens the foot and the top (after alignment): each side's end point slides along its own
/// curve (its first or last cubic, extended past its end where the point must move outwards)
/// to the height of the two ends' mean, so the foot and the top are level. Sides that are not
/// whole cubic polygons (3k + 1 points, k >= 1) are left alone.
void flattenEnds(BranchSides& sides);

/// Widths by age on an aligned branch (its midline vertical at x = midX): each side curve is
/// turned about Z and moved sideways, its shape kept, so the foot is `lowerWidth` wide and the
/// top `upperWidth` (D_x of the lower and of the upper points). A side too short to lean that
/// far (|w_l - w_(l-1)| / 2 longer than the curve's chord) is made to lean as far as it can.
/// Sides with fewer than two points are left alone.
void setWidths(BranchSides& sides, double midX, double lowerWidth, double upperWidth);

/// Joins children to their parent (the last step of DrawBranch): one child's lower-left and
/// lower-right points move onto the parent's upper-left and upper-right; of several, the
/// leftmost child's lower-left joins the parent's upper-left and the rightmost's lower-right its
/// upper-right. Children grow from the parent's tip, so "leftmost" is read from where each
/// goes: its top's midpoint across the parent's top (its top taken as far up the normal of its
/// foot line, which stays put where a child seen end-on spins about its foot). Children within
/// half the parent's top width plus an eighth of the children's mean height of the outermost
/// share the joint, each moving part of the way (smoothly by how near it is), so the joint
/// never jumps from one child to another as they cross. A moved point takes its tangent handle
/// along, so the side curve keeps its shape at the joint. `firmness` (0..1) scales every move:
/// how firmly the parent holds the joint (a parent seen end-on lets go,
/// core/tree/branch_drawing.hpp jointFirmness).
void connectToParent(const BranchSides& parent, std::vector<BranchSides*>& children, double firmness = 1);

}  // namespace ink
