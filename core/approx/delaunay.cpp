#include "core/approx/delaunay.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace ink {

namespace {

struct Tri {
  std::uint32_t v[3];
  glm::dvec2 centre;  // circumcircle
  double radius2;
  bool alive;
};

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

Tri makeTri(const std::vector<glm::dvec2>& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (cross2(p[b] - p[a], p[c] - p[a]) < 0) std::swap(b, c);
  Tri t{{a, b, c}, {0, 0}, INFINITY, true};
  const glm::dvec2 A = p[a], B = p[b] - A, C = p[c] - A;
  const double d = 2 * cross2(B, C);
  if (std::abs(d) > 0) {
    const double b2 = B.x * B.x + B.y * B.y, c2 = C.x * C.x + C.y * C.y;
    const glm::dvec2 u{(C.y * b2 - B.y * c2) / d, (B.x * c2 - C.x * b2) / d};
    t.centre = A + u;
    t.radius2 = u.x * u.x + u.y * u.y;
  }
  return t;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> triangulatePoints(const std::vector<glm::dvec2>& input) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const std::size_t n = input.size();
  if (n < 3) return out;
  glm::dvec2 lo = input[0], hi = input[0];
  for (glm::dvec2 q : input) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const glm::dvec2 mid = (lo + hi) / 2.0;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-12});
  // Working copy with a super triangle far around everything (its 3 corners at n, n+1, n+2).
  std::vector<glm::dvec2> p(input);
  p.push_back(mid + span * glm::dvec2{-40, -30});
  p.push_back(mid + span * glm::dvec2{40, -30});
  p.push_back(mid + span * glm::dvec2{0, 40});
  std::vector<Tri> tris{makeTri(p, n, n + 1, n + 2)};
  std::vector<std::array<std::uint32_t, 2>> hole;
  std::vector<std::size_t> bad;
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::dvec2 q = p[i];
    bad.clear();
    for (std::size_t t = 0; t < tris.size(); ++t) {
      if (!tris[t].alive) continue;
      const glm::dvec2 d = q - tris[t].centre;
      if (d.x * d.x + d.y * d.y < tris[t].radius2 * (1 + 1e-12)) bad.push_back(t);
    }
    // The hole's rim: edges of bad triangles not shared by another bad triangle.
    hole.clear();
    for (std::size_t t : bad)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = tris[t].v[e], b = tris[t].v[(e + 1) % 3];
        auto twin = std::find(hole.begin(), hole.end(), std::array<std::uint32_t, 2>{b, a});
        if (twin != hole.end()) {
          *twin = hole.back();
          hole.pop_back();
        } else {
          hole.push_back({a, b});
        }
      }
    for (std::size_t t : bad) tris[t].alive = false;
    // Reuse dead slots so the scan stays proportional to the live triangles.
    std::size_t slot = 0;
    for (const auto& e : hole) {
      while (slot < tris.size() && tris[slot].alive) ++slot;
      const Tri t = makeTri(p, e[0], e[1], i);
      if (slot < tris.size()) tris[slot] = t;
      else tris.push_back(t);
    }
  }
  for (const Tri& t : tris)
    if (t.alive && t.v[0] < n && t.v[1] < n && t.v[2] < n) out.push_back({t.v[0], t.v[1], t.v[2]});
  return out;
}

}  // namespace ink
