#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/model/delaunay.hpp"

namespace ink {
namespace {

// Convex hull vertex count (monotone chain, collinear points left out).
std::size_t hullSize(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> h;
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t start = h.size();
    for (Vec2 q : p) {
      while (h.size() >= start + 2 && orient(h[h.size() - 2], h.back(), q) <= 0) h.pop_back();
      h.push_back(q);
    }
    h.pop_back();
    std::reverse(p.begin(), p.end());
  }
  return h.size();
}

// Exact-minded in-circle test with an absolute margin, independent of the one under test.
bool strictlyInside(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  Vec2 A = a - p, B = b - p, C = c - p;
  double det = glm::dot(A, A) * (B.x * C.y - B.y * C.x) - glm::dot(B, B) * (A.x * C.y - A.y * C.x) +
               glm::dot(C, C) * (A.x * B.y - A.y * B.x);
  return det > 1e-9;
}

TEST(Delaunay, random_points_have_empty_circumcircles_and_cover_the_hull) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int round = 0; round < 20; ++round) {
    std::vector<Vec2> pts;
    int n = 4 + round * 3;
    for (int i = 0; i < n; ++i) pts.push_back({u(rng), u(rng)});
    Triangulation t = delaunay(pts);
    // Euler: a triangulation of the convex hull of n points with h on the hull has 2n - 2 - h.
    EXPECT_EQ(t.triangles.size(), std::size_t(2 * n - 2) - hullSize(pts)) << "round " << round;
    for (const auto& tri : t.triangles) {
      Vec2 a = pts[tri[0]], b = pts[tri[1]], c = pts[tri[2]];
      EXPECT_GT(orient(a, b, c), 0);
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (i != tri[0] && i != tri[1] && i != tri[2]) EXPECT_FALSE(strictlyInside(a, b, c, pts[i]));
    }
  }
}

TEST(Delaunay, every_point_is_a_vertex) {
  std::vector<Vec2> pts = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.4}, {0.2, 0.7}};
  Triangulation t = delaunay(pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    bool used = false;
    for (const auto& tri : t.triangles) used = used || std::find(tri.begin(), tri.end(), i) != tri.end();
    EXPECT_TRUE(used) << i;
  }
}

TEST(Delaunay, a_square_of_cocircular_points_gives_two_triangles) {
  Triangulation t = delaunay({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(t.triangles.size(), 2u);
  EXPECT_EQ(t.boundary().size(), 4u);
}

TEST(Delaunay, collinear_or_too_few_points_give_no_triangles) {
  EXPECT_TRUE(delaunay({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).triangles.empty());
  EXPECT_TRUE(delaunay({{0, 0}, {1, 1}}).triangles.empty());
}

TEST(Delaunay, duplicates_are_left_out) {
  Triangulation t = delaunay({{0, 0}, {1, 0}, {0, 1}, {1, 0}});
  EXPECT_EQ(t.triangles.size(), 1u);
}

}  // namespace
}  // namespace ink
