#pragma once
// A branch drawing's anatomy, as DrawBranch needs it (dissertation 8.4.2): its two SIDES are the
// two open curves with the largest vertical extent (a branch is drawn upright), left and right
// by their mean x; its BODY is its first closed filled curve (redrawn from the adjusted sides,
// so widths by age and connections carry the fill); every other curve (bark marks) follows the
// branch's placement. The curves are named once, by id, from the element's front view, so
// every in-between of the element uses the same ones; which side is left is read per drawing.
#include <span>
#include <string>

#include "core/stroke/stroke.hpp"

namespace ink {

struct BranchAnatomy {
  std::string sideA, sideB;  // ids of the side curves; empty when the drawing has not two open curves
  std::string body;          // id of the body, or empty
  bool hasSides() const { return !sideA.empty() && !sideB.empty(); }
  bool operator==(const BranchAnatomy&) const = default;
};

/// The anatomy of a branch drawing (model px, drawn upright).
BranchAnatomy readBranchAnatomy(std::span<const Stroke> drawing);

/// Where the anatomy's curves are in one drawing of the element: indices (-1 when the drawing
/// lacks the curve, e.g. hidden in this view), left and right by mean x, and whether each
/// side's points run from its top (then its foot is its last point).
struct AnatomyInDrawing {
  int left = -1, right = -1, body = -1;
  bool leftFromTop = false, rightFromTop = false;
  bool hasSides() const { return left >= 0 && right >= 0; }
};
AnatomyInDrawing findAnatomy(const BranchAnatomy& anatomy, std::span<const Stroke> drawing);

}  // namespace ink
