#pragma once
// Where a stroke is: bounds, distance from a point to its curve, points along it. Shared by the
// hit tests of the select and eraser tools, oversketch and fit-to-drawing.
#include <vector>

#include "core/geom/box.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Bounds of the control points (they contain the curve), grown by half the widest width when
/// `withWidth`.
Box pathBounds(const StrokePath& path, bool withWidth = false);
/// Widest width of the path (scene px); 0 for an empty path.
double maxWidth(const StrokePath& path);

/// A position on a path: segment index + parameter in it, as one number seg + t (0..n).
struct PathHit {
  double u = 0;
  double distance = 0;  // scene px, from the query point to the centre line
};
/// Nearest point of the centre line to q (a dot: its only point). Empty path: distance inf.
PathHit nearestOnPath(const StrokePath& path, Vec2 q);
/// Point of the centre line at position u (seg + t).
Vec2 pathPointAt(const StrokePath& path, double u);

/// Points along the curve, `perSegment` per cubic (and the last end point); a dot gives one.
std::vector<Vec2> sampleCurve(const StrokePath& path, int perSegment = 16);
/// Arc length of the whole centre line (scene px).
double pathLength(const StrokePath& path);

/// Distance from q to the segment [a, b].
double distanceToSegment(Vec2 q, Vec2 a, Vec2 b);

}  // namespace ink
