#pragma once
// TriangleTree::forEachNear, a template (inlined into the ray casts): slab tests on the boxes.
#include <algorithm>
#include <cmath>

namespace ink {

template <class Visit>
void TriangleTree::forEachNear(const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax,
                               Visit&& visit) const {
  if (nodes.empty()) return;
  const glm::dvec3 inv{1 / d.x, 1 / d.y, 1 / d.z};
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes[stack[--top]];
    double t0 = tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
      double near = (double(node.lo[a]) - o[a]) * inv[a], far = (double(node.hi[a]) - o[a]) * inv[a];
      if (std::isnan(near) || std::isnan(far)) {  // along a slab's face: inside when o is
        if (o[a] < node.lo[a] || o[a] > node.hi[a]) { t0 = 1; t1 = 0; }
        continue;
      }
      if (near > far) std::swap(near, far);
      t0 = std::max(t0, near);
      t1 = std::min(t1, far);
    }
    if (t0 > t1 * (1 + 1e-9) + 1e-9) continue;
    const std::uint32_t self = std::uint32_t(&node - nodes.data());
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) visit(order[i]);
    } else if (top + 2 <= 64) {
      stack[top++] = node.first;
      stack[top++] = self + 1;
    }
  }
}

}  // namespace ink
