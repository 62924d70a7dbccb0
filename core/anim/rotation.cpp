#include "core/anim/rotation.hpp"

#include <cmath>

#include <glm/trigonometric.hpp>

namespace ink {

// glm matrices are column-major: each dvec3 below is one column (the image of an axis).

glm::dmat3 rotateX(double degrees) {
  const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
  return glm::dmat3({1, 0, 0}, {0, c, s}, {0, -s, c});
}

glm::dmat3 rotateY(double degrees) {
  const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
  return glm::dmat3({c, 0, -s}, {0, 1, 0}, {s, 0, c});
}

glm::dmat3 rotateZ(double degrees) {
  const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
  return glm::dmat3({c, s, 0}, {-s, c, 0}, {0, 0, 1});
}

glm::dmat3 rotationOf(const Orientation& o) {
  return rotateY(o.yaw) * rotateX(o.pitch) * rotateZ(o.roll);
}

}  // namespace ink
