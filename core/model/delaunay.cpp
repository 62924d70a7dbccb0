#include "core/model/delaunay.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool inCircumcircle(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  Vec2 A = a - p, B = b - p, C = c - p;
  double a2 = glm::dot(A, A), b2 = glm::dot(B, B), c2 = glm::dot(C, C);
  double det = A.x * (B.y * c2 - b2 * C.y) - A.y * (B.x * c2 - b2 * C.x) + a2 * (B.x * C.y - B.y * C.x);
  // Relative to the size of the terms (the permanent): cocircular points (a square grid) count
  // as outside, so insertion order decides their diagonal without creating slivers.
  double scale = std::abs(A.x) * (std::abs(B.y) * c2 + b2 * std::abs(C.y)) +
                 std::abs(A.y) * (std::abs(B.x) * c2 + b2 * std::abs(C.x)) +
                 a2 * (std::abs(B.x * C.y) + std::abs(B.y * C.x));
  return det > 1e-12 * scale;
}

std::vector<std::pair<std::size_t, std::size_t>> Triangulation::boundary() const {
  std::vector<std::pair<std::size_t, std::size_t>> edges, out;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) edges.push_back({t[k], t[(k + 1) % 3]});
  for (const auto& e : edges) {
    bool shared = std::any_of(edges.begin(), edges.end(),
                              [&](const auto& f) { return f.first == e.second && f.second == e.first; });
    if (!shared) out.push_back(e);
  }
  return out;
}

Triangulation delaunay(const std::vector<Vec2>& points) {
  Triangulation tri;
  tri.points = points;
  std::size_t n = points.size();
  if (n < 3) return tri;
  Vec2 lo = points[0], hi = points[0];
  for (Vec2 p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  Vec2 mid = 0.5 * (lo + hi);
  // A super triangle far outside every point; its corners are indices n, n+1, n+2.
  std::vector<Vec2> all = points;
  double big = 1e4 * extent;
  all.push_back(mid + Vec2{-big, -big});
  all.push_back(mid + Vec2{big, -big});
  all.push_back(mid + Vec2{0, big});
  std::vector<std::array<std::size_t, 3>> tris{{n, n + 1, n + 2}};

  for (std::size_t i = 0; i < n; ++i) {
    Vec2 p = points[i];
    bool duplicate = false;
    for (std::size_t j = 0; j < i && !duplicate; ++j) duplicate = points[j] == p;
    if (duplicate) continue;
    std::vector<std::pair<std::size_t, std::size_t>> cavity;
    std::vector<std::array<std::size_t, 3>> kept;
    for (const auto& t : tris) {
      if (inCircumcircle(all[t[0]], all[t[1]], all[t[2]], p)) {
        for (int k = 0; k < 3; ++k) cavity.push_back({t[k], t[(k + 1) % 3]});
      } else {
        kept.push_back(t);
      }
    }
    if (cavity.empty()) {  // on a circumcircle only: insert into the triangle that holds it
      for (std::size_t k = 0; k < kept.size(); ++k) {
        const auto& t = kept[k];
        if (orient(all[t[0]], all[t[1]], p) >= 0 && orient(all[t[1]], all[t[2]], p) >= 0 &&
            orient(all[t[2]], all[t[0]], p) >= 0) {
          for (int e = 0; e < 3; ++e) cavity.push_back({t[e], t[(e + 1) % 3]});
          kept.erase(kept.begin() + std::ptrdiff_t(k));
          break;
        }
      }
    }
    // The cavity's outline: edges not shared by two removed triangles.
    for (const auto& e : cavity) {
      bool shared = std::any_of(cavity.begin(), cavity.end(),
                                [&](const auto& f) { return f.first == e.second && f.second == e.first; });
      if (!shared && orient(all[e.first], all[e.second], p) > 0) kept.push_back({e.first, e.second, i});
    }
    tris = std::move(kept);
  }
  for (const auto& t : tris)
    if (t[0] < n && t[1] < n && t[2] < n) tri.triangles.push_back(t);
  return tri;
}

}  // namespace ink
