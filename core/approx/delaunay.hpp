#pragma once
// Delaunay triangulation of a few thousand points in the plane (Bowyer-Watson; core/model/
// delaunay.hpp is meant for tens of extremes and keeps more per point): the flat
// layout an inflated object's two sheets share. Quadratic in the worst case, which at the
// sizes an object's `detail` allows stays well inside the build budget.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace ink {

/// Triangles over `points` (indices), counter-clockwise in the points' axes (positive
/// cross product). Points should be distinct and of moderate magnitude (scale them first).
std::vector<std::array<std::uint32_t, 3>> triangulatePoints(const std::vector<glm::dvec2>& points);

}  // namespace ink
