#pragma once
// Delaunay triangulation of a few 2D points (the extremes of a model on two irregular channels),
// by incremental Bowyer-Watson insertion. Meant for tens of points, built once per model.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

struct Triangulation {
  std::vector<Vec2> points;                           // as given
  std::vector<std::array<std::size_t, 3>> triangles;  // indices into points, counter-clockwise

  /// Edges that belong to exactly one triangle (the outline of the triangulated region), each
  /// oriented as in its triangle.
  std::vector<std::pair<std::size_t, std::size_t>> boundary() const;
};

/// Triangulates the points: no point lies strictly inside any triangle's circumcircle. Exact
/// duplicates are left out (the first is used). Fewer than 3 points, or all on one line, give
/// no triangles.
Triangulation delaunay(const std::vector<Vec2>& points);

/// True when p lies strictly inside the circumcircle of the counter-clockwise triangle abc.
bool inCircumcircle(Vec2 a, Vec2 b, Vec2 c, Vec2 p);

/// Signed twice-area of abc (positive when counter-clockwise).
double orient(Vec2 a, Vec2 b, Vec2 c);

}  // namespace ink
