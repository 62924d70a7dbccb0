#include "core/anim/view_angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/anim/rotation.hpp"

namespace ink {

namespace {

Instance at(glm::dvec3 position, Orientation o = {}) {
  Instance i;
  i.id = "i1";
  i.modelId = "m1";
  i.position = position;
  i.orientation = o;
  return i;
}

// A camera orbiting `target` at distance 1000 by (yaw, pitch), looking at it.
Camera orbiting(glm::dvec3 target, double yaw, double pitch, double roll = 0) {
  Camera c;
  c.orientation = {yaw, pitch, roll};
  c.position = target + rotationOf(c.orientation) * glm::dvec3{0, 0, -1000};
  return c;
}

}  // namespace

TEST(ViewAngles, camera_at_rest_sees_the_front_upright) {
  ViewAngles a = viewAngles(at({0, 0, 0}), Camera{});
  EXPECT_NEAR(a.yaw, 0, 1e-9);
  EXPECT_NEAR(a.pitch, 0, 1e-9);
  EXPECT_NEAR(a.roll, 0, 1e-9);
}

TEST(ViewAngles, an_instance_turned_by_30_shows_yaw_30) {
  ViewAngles a = viewAngles(at({0, 0, 0}, {30, 0, 0}), Camera{});
  EXPECT_NEAR(a.yaw, 30, 1e-9);
  EXPECT_NEAR(a.pitch, 0, 1e-9);
  EXPECT_NEAR(a.roll, 0, 1e-9);
}

TEST(ViewAngles, a_camera_orbiting_by_minus_30_gives_the_same_view_as_the_instance_turning) {
  const glm::dvec3 target{200, -50, 300};
  Camera cam = orbiting(target, -30, 0);
  EXPECT_GT(cam.position.x, target.x);  // moved to the instance's left (our right at rest)
  ViewAngles a = viewAngles(at(target), cam);
  EXPECT_NEAR(a.yaw, 30, 1e-9);
  EXPECT_NEAR(a.pitch, 0, 1e-9);
  EXPECT_NEAR(a.roll, 0, 1e-9);
}

TEST(ViewAngles, a_camera_above_looking_down_sees_positive_pitch) {
  Camera cam = orbiting({0, 0, 0}, 0, -45);
  EXPECT_LT(cam.position.y, 0);  // above: +y is down
  ViewAngles a = viewAngles(at({0, 0, 0}), cam);
  EXPECT_NEAR(a.pitch, 45, 1e-9);
  EXPECT_NEAR(a.yaw, 0, 1e-9);
  EXPECT_NEAR(a.roll, 0, 1e-9);
  // Tipping the instance forward by 20 shows more of its top.
  EXPECT_NEAR(viewAngles(at({0, 0, 0}, {0, 20, 0}), cam).pitch, 65, 1e-9);
}

TEST(ViewAngles, yaw_and_pitch_orbit_together_stay_upright) {
  ViewAngles a = viewAngles(at({0, 0, 0}), orbiting({0, 0, 0}, -70, -30));
  EXPECT_NEAR(a.yaw, 70, 1e-9);
  EXPECT_NEAR(a.pitch, 30, 1e-9);
  EXPECT_NEAR(a.roll, 0, 1e-9);
}

TEST(ViewAngles, yaw_wraps_into_0_to_360) {
  EXPECT_NEAR(viewAngles(at({0, 0, 0}, {-30, 0, 0}), Camera{}).yaw, 330, 1e-9);
  EXPECT_NEAR(viewAngles(at({0, 0, 0}, {400, 0, 0}), Camera{}).yaw, 40, 1e-9);
  EXPECT_NEAR(viewAngles(at({0, 0, 0}), orbiting({0, 0, 0}, 90, 0)).yaw, 270, 1e-9);
  EXPECT_EQ(wrapDegrees360(360), 0);
  EXPECT_EQ(wrapDegrees360(-720), 0);
}

TEST(ViewAngles, wrapping_gives_what_fmod_gave_bit_for_bit) {
  // wrapDegrees360 skips std::fmod within a turn either way; this is the formula it replaced.
  auto before = [](double degrees) {
    double a = std::fmod(degrees, 360.0);
    if (a < 0) a += 360;
    return a >= 360 ? 0 : a;
  };
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (double turn = -3; turn <= 3; ++turn)
    for (double offset : {0.0, 90.0, 180.0}) {
      const double v = turn * 360 + offset;
      angles.insert(angles.end(), {v, std::nextafter(v, -INFINITY), std::nextafter(v, INFINITY)});
    }
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> any(-1000, 1000);
  for (int k = 0; k < 2000; ++k) angles.push_back(any(rng));
  for (double a : angles) {
    const double now = wrapDegrees360(a), then = before(a);
    EXPECT_TRUE(std::memcmp(&now, &then, sizeof now) == 0 || (std::isnan(now) && std::isnan(then))) << a;
  }
}

TEST(ViewAngles, pitch_is_clamped_to_a_quarter_turn) {
  ViewAngles a = viewAngles(at({0, 0, 0}, {0, 120, 0}), Camera{});
  EXPECT_LE(a.pitch, 90);
  EXPECT_GE(a.pitch, -90);
  EXPECT_NEAR(a.pitch, 60, 1e-9);  // tipped past the top: we see it from above, upside down
}

TEST(ViewAngles, rolls_of_the_instance_and_the_camera_turn_the_drawing_opposite_ways) {
  EXPECT_NEAR(viewAngles(at({0, 0, 0}, {0, 0, 25}), Camera{}).roll, 25, 1e-9);
  Camera rolled;
  rolled.orientation.roll = 25;
  EXPECT_NEAR(viewAngles(at({0, 0, 0}), rolled).roll, -25, 1e-9);
  EXPECT_NEAR(viewAngles(at({0, 0, 0}, {0, 0, 25}), rolled).roll, 0, 1e-9);
}

}  // namespace ink
