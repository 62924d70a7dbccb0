#include "core/render/fill_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

constexpr std::uint32_t kFill = 0xFF336699u;

struct Filled {
  std::vector<InkVertex> v;
  std::vector<std::uint32_t> i;
  double area() const { return test::areaOfColour(v, i, kFill); }
};

Filled fill(const std::vector<std::vector<Vec2>>& rings) {
  Filled f;
  MeshWriter w{f.v, f.i};
  appendEvenOddFill(rings, kFill, w);
  for (const InkVertex& v : f.v) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
  for (std::uint32_t k : f.i) EXPECT_LT(k, f.v.size());
  return f;
}

std::vector<Vec2> square(double x, double y, double side) { return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}; }

// Even-odd area by point sampling on a fine grid: an independent measure.
double sampledArea(const std::vector<std::vector<Vec2>>& rings, double lo, double hi, int n) {
  double cell = (hi - lo) / n, area = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      Vec2 p{lo + (a + 0.5) * cell, lo + (b + 0.5) * cell};
      bool inside = false;
      for (const auto& r : rings)
        for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
          if ((r[i].y > p.y) != (r[j].y > p.y) && p.x < r[i].x + (r[j].x - r[i].x) * (p.y - r[i].y) / (r[j].y - r[i].y))
            inside = !inside;
      if (inside) area += cell * cell;
    }
  return area;
}

TEST(Fill, a_square_fills_exactly_its_area) {
  EXPECT_NEAR(fill({square(10, 20, 100)}).area(), 10000.0, 1e-6);
}

TEST(Fill, a_closed_ring_inside_cuts_a_hole_and_one_inside_that_fills_again) {
  EXPECT_NEAR(fill({square(0, 0, 100), square(25, 25, 50)}).area(), 10000.0 - 2500.0, 1e-6);
  EXPECT_NEAR(fill({square(0, 0, 100), square(25, 25, 50), square(40, 40, 20)}).area(), 10000.0 - 2500.0 + 400.0, 1e-6);
}

TEST(Fill, a_self_intersecting_figure_eight_fills_by_even_odd) {
  // A bow tie: two triangles meeting at (50, 50), 2500 px² each.
  EXPECT_NEAR(fill({{{0, 0}, {100, 100}, {100, 0}, {0, 100}}}).area(), 5000.0, 1e-6);
  // A pentagram: even-odd leaves the central pentagon empty.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    double a = 2 * M_PI * (2 * k) / 5 - M_PI / 2;
    star.push_back({50 + 50 * std::cos(a), 50 + 50 * std::sin(a)});
  }
  double sampled = sampledArea({star}, 0, 100, 400);
  EXPECT_NEAR(fill({star}).area(), sampled, 0.01 * sampled);
}

TEST(Fill, random_self_intersecting_polygons_match_sampled_even_odd_area) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 100);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec2> ring;
    for (int k = 0; k < 12; ++k) ring.push_back({u(rng), u(rng)});
    double sampled = sampledArea({ring}, 0, 100, 300);
    EXPECT_NEAR(fill({ring}).area(), sampled, 0.02 * sampled + 5) << "trial " << trial;
  }
}

TEST(Fill, degenerate_rings_add_nothing_and_never_nan) {
  EXPECT_EQ(fill({}).v.size(), 0u);
  EXPECT_EQ(fill({{{1, 1}}}).v.size(), 0u);
  EXPECT_EQ(fill({{{1, 1}, {5, 5}}}).area(), 0.0);
  EXPECT_NEAR(fill({{{0, 0}, {10, 10}, {20, 20}}}).area(), 0.0, 1e-9);           // collinear
  EXPECT_NEAR(fill({{{3, 3}, {3, 3}, {3, 3}, {3, 3}}}).area(), 0.0, 1e-9);        // one point repeated
  EXPECT_NEAR(fill({{{0, 0}, {0, 0}, {10, 0}, {10, 0}, {10, 10}, {0, 10}}}).area(), 100.0, 1e-6);
  EXPECT_NEAR(fill({{{0, 0}, {NAN, 4}, {10, 0}, {10, 10}, {INFINITY, 1}, {0, 10}}}).area(), 100.0, 1e-6);
  EXPECT_NEAR(fill({square(0, 0, 10), square(0, 0, 10)}).area(), 0.0, 1e-6);     // cancels out
}

TEST(Fill, huge_polygons_are_bounded) {
  // A dense spiral of 200,000 points: thinned to the edge budget rather than taking seconds.
  std::vector<Vec2> spiral;
  for (int k = 0; k < 200000; ++k) {
    double a = k * 0.01, r = 10 + a;
    spiral.push_back({r * std::cos(a), r * std::sin(a)});
  }
  Filled f = fill({spiral});
  EXPECT_GT(f.v.size(), 0u);
  EXPECT_LE(f.v.size(), 4u * kMaxFillWork);  // each edge visit emits at most half a trapezoid
}

}  // namespace
}  // namespace ink
