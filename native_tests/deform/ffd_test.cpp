#include "core/deform/ffd.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace ink {

namespace {

// Points scattered over (and a little around) the box, plus its corners and edge midpoints.
std::vector<Vec2> pointsOver(Vec2 min, Vec2 max, unsigned seed, int count = 200) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec2> out{min, max, {min.x, max.y}, {max.x, min.y}, (min + max) * 0.5, {min.x, (min.y + max.y) / 2}};
  for (int k = 0; k < count; ++k) out.push_back(min + (max - min) * Vec2{u(rng), u(rng)});
  return out;
}

struct Affine {
  double a, b, c, d;  // linear part, row-major
  Vec2 shift;
  Vec2 operator()(Vec2 p) const { return Vec2{a * p.x + b * p.y, c * p.x + d * p.y} + shift; }
};

}  // namespace

TEST(Ffd, rest_grid_lays_evenly_spaced_points_over_the_box) {
  FfdGrid g = restGrid({10, 20}, {110, 70}, 4, 2);
  ASSERT_EQ(g.points.size(), 5u * 3u);
  EXPECT_EQ(g.at(0, 0), Vec2(10, 20));
  EXPECT_EQ(g.at(4, 2), Vec2(110, 70));
  EXPECT_EQ(g.at(1, 1), Vec2(35, 45));
}

TEST(Ffd, a_flat_box_is_widened_to_one_px_about_its_centre) {
  FfdGrid g = restGrid({5, 0}, {5, 200}, 3, 8);
  EXPECT_EQ(g.min.x, 4.5);
  EXPECT_EQ(g.max.x, 5.5);
  EXPECT_EQ(g.min.y, 0);
  EXPECT_EQ(g.max.y, 200);
}

TEST(Ffd, cell_counts_are_kept_within_one_to_thirty_two) {
  EXPECT_EQ(restGrid({0, 0}, {1, 1}, 0, 99).cellsX, 1);
  EXPECT_EQ(restGrid({0, 0}, {1, 1}, 0, 99).cellsY, 32);
}

// Exact, not approximately: deformation is evaluated as p plus blended lattice displacements,
// and the displacements of an undeformed lattice are exactly zero.
TEST(Ffd, an_undeformed_grid_maps_every_point_to_itself_exactly) {
  for (int cells : {1, 3, 8, 16, 32}) {
    Vec2 min{-1234.5, 1e6}, max{987.25, 1e6 + 333.3};
    FfdGrid g = restGrid(min, max, cells, 33 - cells);
    std::vector<Vec2> points = pointsOver(min, max, unsigned(cells));
    std::vector<Vec2> moved = points;
    deformPoints(g, moved);
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_EQ(moved[k], points[k]) << cells;
      EXPECT_EQ(deformPoint(g, points[k]), points[k]) << cells;
    }
  }
}

TEST(Ffd, a_lattice_moved_by_an_affine_map_moves_points_by_that_map) {
  const std::vector<Affine> maps{{1.2, 0.3, -0.4, 0.9, {15, -7}}, {0.5, 0, 0, 2, {0, 0}}, {0, -1, 1, 0, {300, 40}}};
  for (int cells : {1, 2, 5, 16, 32}) {
    for (const Affine& f : maps) {
      Vec2 min{-50, 10}, max{150, 90};
      FfdGrid g = restGrid(min, max, cells, std::max(1, cells / 2));
      for (Vec2& p : g.points) p = f(p);
      std::vector<Vec2> points = pointsOver(min, max, 7);
      std::vector<Vec2> moved = points;
      deformPoints(g, moved);
      for (std::size_t k = 0; k < points.size(); ++k) {
        // 1e-12 of the box size: rounding of Bernstein sums of up to 33 x 33 terms.
        EXPECT_NEAR(glm::distance(moved[k], f(points[k])), 0.0, 1e-12 * 200) << cells;
      }
    }
  }
}

TEST(Ffd, points_outside_the_box_are_left_where_they_are) {
  FfdGrid g = restGrid({0, 0}, {100, 100}, 4, 4);
  for (Vec2& p : g.points) p = p * 2.0 + Vec2{5, 5};
  for (Vec2 p : {Vec2{-0.001, 50}, Vec2{50, 100.001}, Vec2{1e9, -1e9}}) EXPECT_EQ(deformPoint(g, p), p);
  EXPECT_EQ(deformPoint(g, Vec2{100, 100}), Vec2(205, 205));  // the box edge belongs to the box
}

TEST(Ffd, one_moved_lattice_point_pulls_the_point_it_controls_most) {
  FfdGrid g = restGrid({0, 0}, {90, 90}, 3, 3);
  g.points[1 * 4 + 1] += Vec2{0, 27};  // P_11
  // At (s, t) = (1/3, 1/3) the weight of P_11 is B_1^3(1/3)^2 = (4/9)^2.
  Vec2 p = deformPoint(g, {30, 30});
  EXPECT_NEAR(p.x, 30, 1e-12);
  EXPECT_NEAR(p.y, 30 + 27 * (16.0 / 81.0), 1e-12);
}

TEST(Ffd, deformation_matches_the_direct_tensor_product_sum) {
  const int nx = 6, ny = 4;
  FfdGrid g = restGrid({0, 0}, {60, 40}, nx, ny);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-8, 8);
  for (Vec2& p : g.points) p += Vec2{jitter(rng), jitter(rng)};
  auto b = [](int n, int i, double s) {
    double c = 1;
    for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
    return c * std::pow(s, i) * std::pow(1 - s, n - i);
  };
  for (Vec2 p : pointsOver(g.min, g.max, 11, 50)) {
    double s = p.x / 60, t = p.y / 40;
    Vec2 expected{0, 0};
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) expected += b(nx, i, s) * b(ny, j, t) * g.at(i, j);
    EXPECT_NEAR(glm::distance(deformPoint(g, p), expected), 0.0, 1e-10);
  }
}

TEST(Ffd, thirty_two_cells_stay_accurate_near_the_box_edges) {
  // High-degree Bernstein sums near s = 0 or 1 are where naive power forms lose precision.
  FfdGrid g = restGrid({0, 0}, {1, 1}, 32, 32);
  Affine f{2, 0.5, -0.25, 1, {3, 4}};
  for (Vec2& p : g.points) p = f(p);
  for (double s : {0.0, 1e-9, 1e-3, 0.5, 1 - 1e-3, 1 - 1e-9, 1.0})
    for (double t : {0.0, 1e-6, 0.999999, 1.0}) EXPECT_NEAR(glm::distance(deformPoint(g, {s, t}), f({s, t})), 0.0, 1e-13);
}

TEST(Ffd, a_malformed_grid_leaves_points_alone) {
  FfdGrid g = restGrid({0, 0}, {10, 10}, 2, 2);
  g.points.pop_back();
  EXPECT_EQ(deformPoint(g, {5, 5}), Vec2(5, 5));
}

}  // namespace ink
