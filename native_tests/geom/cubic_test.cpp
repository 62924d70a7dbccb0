#include "core/geom/cubic.hpp"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

namespace ink {

TEST(Cubic, split_halves_trace_the_same_curve) {
  Cubic c{{Vec2{0, 0}, Vec2{10, 30}, Vec2{40, -20}, Vec2{50, 10}}};
  auto [a, b] = c.split(0.3);
  for (double u : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_NEAR(glm::distance(a.at(u), c.at(0.3 * u)), 0.0, 1e-9);
    EXPECT_NEAR(glm::distance(b.at(u), c.at(0.3 + 0.7 * u)), 0.0, 1e-9);
  }
}

TEST(Cubic, length_of_a_straight_segment_is_its_chord) {
  Cubic c{{Vec2{0, 0}, Vec2{1, 0}, Vec2{2, 0}, Vec2{3, 0}}};
  EXPECT_NEAR(c.length(), 3.0, 1e-9);
}

TEST(Cubic, nearest_point_on_a_curve) {
  Cubic c{{Vec2{0, 0}, Vec2{10, 0}, Vec2{20, 0}, Vec2{30, 0}}};
  EXPECT_NEAR(c.nearestT(Vec2{15, 7}), 0.5, 1e-9);
  EXPECT_NEAR(c.nearestT(Vec2{-5, 1}), 0.0, 1e-12);
}

}  // namespace ink

namespace ink {

TEST(Cubic, nearest_point_agrees_with_a_brute_force_search) {
  // Curves with loops and cusps have several basins; the nearest one must be found.
  std::vector<Cubic> curves{
      Cubic{{Vec2{0, 0}, Vec2{100, 100}, Vec2{-50, 100}, Vec2{50, 0}}},
      Cubic{{Vec2{0, 0}, Vec2{60, 0}, Vec2{-10, 30}, Vec2{50, 30}}},
      Cubic{{Vec2{0, 0}, Vec2{200, 0}, Vec2{-100, 0}, Vec2{100, 0}}}};
  for (const Cubic& c : curves) {
    for (int qx = -20; qx <= 80; qx += 7) {
      for (int qy = -20; qy <= 80; qy += 9) {
        Vec2 q{qx, qy};
        double brute = 1e300;
        for (int i = 0; i <= 20000; ++i) brute = std::min(brute, glm::distance(c.at(i / 20000.0), q));
        EXPECT_LE(glm::distance(c.at(c.nearestT(q)), q), brute + 1e-6) << qx << "," << qy;
      }
    }
  }
}

}  // namespace ink
