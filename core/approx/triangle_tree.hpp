#pragma once
// A bounding-box tree over a mesh's triangles in object space, built once per object, so a
// ray in any pose (turned into object space) visits a few dozen triangles instead of all.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace ink {

struct TriangleTree {
  struct Node {
    glm::vec3 lo{0}, hi{0};
    std::uint32_t first = 0;  // leaf: first index into `order`; inner: the right child's node
    std::uint32_t count = 0;  // leaf: triangles; inner: 0 (the left child follows the node)
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> order;  // triangle indices, leaves' runs
  std::size_t triangles = 0;         // how many triangles it was built over

  void build(const std::vector<glm::vec3>& vertices, const std::vector<std::array<std::uint32_t, 3>>& tris);
  /// Calls visit(triangle) for every triangle whose box the ray o + t d (t in tMin..tMax) meets.
  template <class Visit>
  void forEachNear(const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax, Visit&& visit) const;
};

}  // namespace ink

#include "core/approx/triangle_tree_walk.hpp"
