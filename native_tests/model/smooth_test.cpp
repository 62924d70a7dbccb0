#include <gtest/gtest.h>

#include "core/model/inbetween.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

// The first point of a one-curve model whose extremes at `yaws` put it at `where`.
Model zigzag(const std::vector<double>& yaws, const std::vector<Vec2>& where, BlendMode mode) {
  std::size_t i = 0;
  Model m = test::yawModel(yaws, [&](double) {
    Vec2 p = where[i++];
    return std::vector<Stroke>{test::strokeThrough("a", {p, p + Vec2{10, 0}})};
  });
  m.blend = mode;
  return m;
}

Vec2 pointAt(const Model& m, double yaw) { return inbetween(m, {yaw, 0})[0].path.points[0]; }

// Left and right derivatives at yaw (finite differences of step h).
std::pair<Vec2, Vec2> slopes(const Model& m, double yaw, double h = 1e-4) {
  Vec2 p = pointAt(m, yaw);
  return {(p - pointAt(m, yaw - h)) / h, (pointAt(m, yaw + h) - p) / h};
}

TEST(SmoothBlend, passes_through_every_extreme) {
  std::vector<Vec2> where = {{0, 0}, {10, 30}, {40, 10}, {50, 60}};
  Model m = zigzag({0, 30, 90, 120}, where, BlendMode::Smooth);
  EXPECT_EQ(pointAt(m, 0), where[0]);
  EXPECT_EQ(pointAt(m, 30), where[1]);
  EXPECT_EQ(pointAt(m, 90), where[2]);
  EXPECT_EQ(pointAt(m, 120), where[3]);
}

TEST(SmoothBlend, has_a_continuous_derivative_at_an_interior_extreme_where_linear_kinks) {
  std::vector<Vec2> where = {{0, 0}, {10, 30}, {40, 10}, {50, 60}};
  for (double yaw : {30.0, 90.0}) {
    auto [left, right] = slopes(zigzag({0, 30, 90, 120}, where, BlendMode::Smooth), yaw);
    EXPECT_NEAR(glm::length(left - right), 0.0, 1e-3 * glm::length(left)) << yaw;
    auto [l, r] = slopes(zigzag({0, 30, 90, 120}, where, BlendMode::Linear), yaw);
    EXPECT_GT(glm::length(l - r), 0.3 * glm::length(l)) << yaw;
  }
}

TEST(SmoothBlend, wraps_round_with_the_yaw) {
  std::vector<Vec2> where = {{0, 0}, {30, 10}, {0, 20}, {-30, 10}};
  Model m = zigzag({0, 90, 180, 270}, where, BlendMode::Smooth);
  auto [left, right] = slopes(m, 0);
  EXPECT_NEAR(glm::length(left - right), 0.0, 1e-3 * glm::length(left));
  EXPECT_EQ(pointAt(m, 270), where[3]);
}

TEST(SmoothBlend, with_two_extremes_is_linear) {
  std::vector<Vec2> where = {{0, 0}, {10, 30}};
  Model s = zigzag({0, 60}, where, BlendMode::Smooth), l = zigzag({0, 60}, where, BlendMode::Linear);
  for (double yaw : {10.0, 25.0, 50.0}) EXPECT_NEAR(glm::length(pointAt(s, yaw) - pointAt(l, yaw)), 0.0, 1e-9);
}

TEST(SmoothBlend, applies_per_axis_on_a_grid) {
  Model m = makeModel("m", "M");
  m.blend = BlendMode::Smooth;
  for (double y : {0.0, 30.0, 60.0})
    for (double p : {0.0, 45.0}) {
      Vec2 q{y * (y == 30 ? 2.0 : 1.0), p};
      m.extremes.push_back({"e", {y, p}, {test::strokeThrough("a", {q, q + Vec2{10, 0}})}});
    }
  auto x = [&](double yaw) { return inbetween(m, {yaw, 20})[0].path.points[0].x; };
  double h = 1e-4, left = (x(30) - x(30 - h)) / h, right = (x(30 + h) - x(30)) / h;
  EXPECT_NEAR(left, right, 1e-3 * std::abs(left));
  m.blend = BlendMode::Linear;
  double l = (x(30) - x(30 - h)) / h, r = (x(30 + h) - x(30)) / h;
  EXPECT_GT(std::abs(l - r), 0.5);
}

}  // namespace
}  // namespace ink
