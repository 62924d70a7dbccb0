#pragma once
// Whether two curves of one extreme lie over each other, so that their drawing order there is
// something the animator sees (a roof overhanging a wall) rather than two faces that only meet
// along an edge. The in-between's drawing order takes an extreme's order of two curves as
// evidence only where they overlap (inbetween_order.hpp).
#include <vector>

#include "core/geom/box.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink {

/// A curve's shape flattened for the test: points along it (scene px), its bounds, half its
/// widest width, and whether it paints an inside (closed and filled).
struct CurveOutline {
  std::vector<Vec2> points;
  Box bounds;
  double halfWidth = 0;
  bool filled = false;
};

CurveOutline curveOutline(const StrokePath& path, bool closedAndFilled);

/// True if part of one curve lies inside the other's fill by more than their outlines' half
/// widths and a pixel (faces sharing an edge, drawn by hand a little over each other, do not
/// overlap).
bool curvesOverlap(const CurveOutline& a, const CurveOutline& b);

}  // namespace ink
