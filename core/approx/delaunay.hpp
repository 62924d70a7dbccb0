#pragma once
// Delaunay triangulation of a few thousand points in the plane (Bowyer-Watson): the flat
// layout an inflated object's two sheets share. Quadratic in the worst case, which at the
// sizes an object's `detail` allows stays well inside the build budget.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace ink {

/// Triangles over `points` (indices), counter-clockwise in the points' axes (positive
/// cross product). Points should be distinct and of moderate magnitude (scale them first).
std::vector<std::array<std::uint32_t, 3>> delaunay(const std::vector<glm::dvec2>& points);

}  // namespace ink
