#pragma once
// 2D points and vectors of the scene, in scene px. Double precision: strokes may sit at
// enormous coordinates and must still fit to sub-pixel accuracy.
#include <glm/vec2.hpp>
#include <glm/geometric.hpp>

namespace ink {

using Vec2 = glm::dvec2;

inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double lengthSquared(Vec2 v) { return glm::dot(v, v); }

}  // namespace ink
