#include "core/render/view_transform.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace ink {

TEST(ViewTransform, degrees_are_normalised_to_a_half_turn_either_way) {
  EXPECT_EQ(normalisedDegrees(0), 0);
  EXPECT_EQ(normalisedDegrees(360), 0);
  EXPECT_EQ(normalisedDegrees(180), -180);
  EXPECT_EQ(normalisedDegrees(-180), -180);
  EXPECT_EQ(normalisedDegrees(195), -165);
  EXPECT_EQ(normalisedDegrees(-735), -15);
  EXPECT_EQ(normalisedDegrees(1e300), normalisedDegrees(1e300));  // finite: some angle, no NaN
  EXPECT_EQ(normalisedDegrees(std::numeric_limits<double>::infinity()), 0);
}

TEST(ViewTransform, quarter_turns_are_exact) {
  EXPECT_EQ(turnOf(90).c, 0);
  EXPECT_EQ(turnOf(90).s, 1);
  EXPECT_EQ(turnOf(-270).s, 1);
  EXPECT_EQ(turnOf(180).c, -1);
  EXPECT_EQ(turnOf(-90).s, -1);
}

TEST(ViewTransform, scene_to_screen_and_back_is_the_identity) {
  View v;
  v.panX = -12.5;
  v.panY = 300;
  v.zoom = 3;
  for (double degrees : {0.0, 15.0, 90.0, 123.0, -45.0}) {
    v.rotation = degrees;
    const Vec2 p{41.25, -7};
    const Vec2 back = screenToScene(sceneToScreen(p, v), v);
    EXPECT_NEAR(back.x, p.x, 1e-12);
    EXPECT_NEAR(back.y, p.y, 1e-12);
    // A turn keeps distances: one scene px is `zoom` CSS px in every direction.
    EXPECT_NEAR(glm::distance(sceneToScreen({0, 0}, v), sceneToScreen({0, 1}, v)), 3, 1e-12);
  }
}

}  // namespace ink
