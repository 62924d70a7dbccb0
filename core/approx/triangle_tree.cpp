#include "core/approx/triangle_tree.hpp"

#include <algorithm>

#include <glm/common.hpp>

namespace ink {

namespace {

constexpr std::uint32_t kLeafSize = 4;

struct Builder {
  const std::vector<glm::vec3>& v;
  const std::vector<std::array<std::uint32_t, 3>>& t;
  std::vector<glm::vec3> centres;
  TriangleTree& tree;

  void node(std::uint32_t first, std::uint32_t count, int depth) {
    const std::uint32_t self = std::uint32_t(tree.nodes.size());
    tree.nodes.emplace_back();
    glm::vec3 lo(INFINITY), hi(-INFINITY), clo(INFINITY), chi(-INFINITY);
    for (std::uint32_t i = first; i < first + count; ++i) {
      for (std::uint32_t k : t[tree.order[i]]) {
        lo = glm::min(lo, v[k]);
        hi = glm::max(hi, v[k]);
      }
      clo = glm::min(clo, centres[tree.order[i]]);
      chi = glm::max(chi, centres[tree.order[i]]);
    }
    tree.nodes[self].lo = lo;
    tree.nodes[self].hi = hi;
    // Depth is capped well inside the walk's stack (a balanced split halves every level).
    if (count <= kLeafSize || depth >= 40) {
      tree.nodes[self].first = first;
      tree.nodes[self].count = count;
      return;
    }
    const glm::vec3 span = chi - clo;
    const int axis = span.x >= span.y && span.x >= span.z ? 0 : (span.y >= span.z ? 1 : 2);
    const std::uint32_t half = count / 2;
    std::nth_element(tree.order.begin() + first, tree.order.begin() + first + half, tree.order.begin() + first + count,
                     [&](std::uint32_t a, std::uint32_t b) { return centres[a][axis] < centres[b][axis]; });
    node(first, half, depth + 1);
    tree.nodes[self].first = std::uint32_t(tree.nodes.size());
    tree.nodes[self].count = 0;
    node(first + half, count - half, depth + 1);
  }
};

}  // namespace

void TriangleTree::build(const std::vector<glm::vec3>& vertices,
                         const std::vector<std::array<std::uint32_t, 3>>& tris) {
  nodes.clear();
  order.resize(tris.size());
  triangles = tris.size();
  if (tris.empty()) return;
  Builder b{vertices, tris, {}, *this};
  b.centres.reserve(tris.size());
  for (const auto& tri : tris) b.centres.push_back((vertices[tri[0]] + vertices[tri[1]] + vertices[tri[2]]) / 3.0f);
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  b.node(0, std::uint32_t(tris.size()), 0);
}

}  // namespace ink
