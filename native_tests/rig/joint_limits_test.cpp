// Joint limits on a turn: keys clamp their angles as they are; a rotation from IK is clamped in
// whichever of its two yaw / pitch / roll forms its clamp turns least.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rig/joint_limits.hpp"

namespace ink {
namespace {

// Angle between two rotations, degrees.
double degreesApart(const glm::dquat& a, const glm::dquat& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) * 180.0 / M_PI;
}

const JointLimits kWideBend{true, -30, 30, -120, 120, -30, 30};  // a pitch range beyond 90

TEST(JointLimits, angles_clamp_each_to_its_range_and_pass_when_off) {
  const JointLimits l{true, -30, 45, -20, 25, -60, 35};
  const BoneAngles c = clampToLimits(l, BoneAngles{100, -50, 10});
  EXPECT_EQ(c.yaw, 45);
  EXPECT_EQ(c.pitch, -20);
  EXPECT_EQ(c.roll, 10);
  const BoneAngles off = clampToLimits(JointLimits{}, BoneAngles{100, -50, 170});
  EXPECT_EQ(off.yaw, 100);
  EXPECT_EQ(off.roll, 170);
}

TEST(JointLimits, a_rotation_within_the_limits_in_its_other_form_is_kept) {
  // Pitch 100 decomposes as (180, 80, 180): clamping that form would swing yaw and roll to 30
  // and turn the bone somewhere else entirely.
  for (const BoneAngles a : {BoneAngles{0, 100, 0}, BoneAngles{20, 110, -15}, BoneAngles{-25, -115, 28}}) {
    const glm::dquat q = rotationFromAngles(a);
    EXPECT_LT(degreesApart(clampToLimits(kWideBend, q), q), 1e-9) << a.yaw << " " << a.pitch << " " << a.roll;
  }
}

TEST(JointLimits, a_rotation_beyond_the_limits_goes_to_the_nearer_clamp) {
  const glm::dquat q = rotationFromAngles(0, 130, 0);
  EXPECT_LT(degreesApart(clampToLimits(kWideBend, q), rotationFromAngles(0, 120, 0)), 1e-9);
  const glm::dquat yawed = rotationFromAngles(50, 10, 0);
  EXPECT_LT(degreesApart(clampToLimits(kWideBend, yawed), rotationFromAngles(30, 10, 0)), 1e-9);
  // Off: unchanged whatever it is.
  EXPECT_EQ(clampToLimits(JointLimits{}, q), q);
}

TEST(JointLimits, the_clamped_rotation_is_always_within_the_limits_in_one_form) {
  // (Pitch +-90 itself is left out: there yaw and roll turn about one axis, and the form read
  // back from the rotation puts all of it in yaw.)
  const JointLimits l{true, -40, 50, -100, 110, -20, 60};
  for (double y = -180; y < 180; y += 23)
    for (double p = -85; p <= 90; p += 19)
      for (double r = -180; r < 180; r += 29) {
        const BoneAngles a = anglesFromRotation(clampToLimits(l, rotationFromAngles(y, p, r)));
        const BoneAngles b{std::remainder(a.yaw + 180, 360.0), std::remainder(180 - a.pitch, 360.0),
                           std::remainder(a.roll + 180, 360.0)};
        auto in = [&](const BoneAngles& x) {
          const double e = 1e-6;
          return x.yaw >= l.minYaw - e && x.yaw <= l.maxYaw + e && x.pitch >= l.minPitch - e &&
                 x.pitch <= l.maxPitch + e && x.roll >= l.minRoll - e && x.roll <= l.maxRoll + e;
        };
        EXPECT_TRUE(in(a) || in(b)) << y << " " << p << " " << r;
      }
}

TEST(JointLimits, ranges_beyond_half_a_turn_hold_angles_a_whole_turn_away) {
  const JointLimits l{true, 90, 270, -90, 90, -180, 180};  // yaw: the back half
  EXPECT_EQ(clampToLimits(l, BoneAngles{-160, 0, 0}).yaw, 200);  // the same turn, inside
  EXPECT_EQ(clampToLimits(l, BoneAngles{300, 0, 0}).yaw, 270);   // nearer 270 than 90 + 360
  EXPECT_EQ(clampToLimits(l, BoneAngles{0, 0, 0}).yaw, 90);      // 90 away from either end: the lower
  const glm::dquat q = rotationFromAngles(200, 10, 0);  // read back as yaw -160
  EXPECT_LT(degreesApart(clampToLimits(l, q), q), 1e-9);
  EXPECT_NEAR(limitedAngles(l, q).yaw, 200, 1e-9);
}

TEST(JointLimits, a_turn_is_keyed_in_the_form_the_limits_allow) {
  // IK or a drag finds pitch 100 under yaw and roll limited to +-30: keyed as (0, 100, 0), the
  // keys' own clamp (FK, pose edits) then leaves it as it is.
  for (const BoneAngles a : {BoneAngles{0, 100, 0}, BoneAngles{20, 110, -15}}) {
    const BoneAngles k = limitedAngles(kWideBend, rotationFromAngles(a));
    EXPECT_NEAR(k.yaw, a.yaw, 1e-9);
    EXPECT_NEAR(k.pitch, a.pitch, 1e-9);
    EXPECT_NEAR(k.roll, a.roll, 1e-9);
    const BoneAngles keyed = clampToLimits(kWideBend, k);
    EXPECT_LT(degreesApart(rotationFromAngles(keyed), rotationFromAngles(a)), 1e-9);
  }
  // Off: the |pitch| <= 90 form.
  const BoneAngles off = limitedAngles(JointLimits{}, rotationFromAngles(0, 100, 0));
  EXPECT_NEAR(off.pitch, 80, 1e-9);
}

}  // namespace
}  // namespace ink
