// Bone rotations: yaw / pitch / roll in the scene's senses and order, and back again.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/rig/bone_rotation.hpp"

namespace ink {
namespace {

glm::dvec3 turned(const glm::dquat& q, glm::dvec3 v) { return q * v; }

void expectSameRotation(const glm::dquat& a, const glm::dquat& b, double tol, const std::string& what) {
  // q and -q are the same turn.
  EXPECT_NEAR(std::abs(glm::dot(a, b)), 1.0, tol) << what;
  for (glm::dvec3 v : {glm::dvec3{1, 0, 0}, glm::dvec3{0, 1, 0}, glm::dvec3{0, 0, 1}}) {
    const glm::dvec3 d = a * v - b * v;
    EXPECT_LT(glm::length(d), tol) << what;
  }
}

void expectNear(glm::dvec3 a, glm::dvec3 b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-12) << what;
  EXPECT_NEAR(a.y, b.y, 1e-12) << what;
  EXPECT_NEAR(a.z, b.z, 1e-12) << what;
}

TEST(BoneRotation, each_angle_turns_in_the_scenes_sense) {
  expectNear(turned(rotationFromAngles(90, 0, 0), {0, 0, 1}), {1, 0, 0}, "yaw takes +z towards +x");
  expectNear(turned(rotationFromAngles(0, 90, 0), {0, 1, 0}), {0, 0, 1}, "pitch takes +y towards +z");
  expectNear(turned(rotationFromAngles(0, 0, 90), {1, 0, 0}), {0, 1, 0}, "roll takes +x towards +y (clockwise on screen)");
}

TEST(BoneRotation, matches_glm_rotations_about_y_then_x_then_z) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-180, 180);
  for (int k = 0; k < 100; ++k) {
    const double yaw = angle(rng), pitch = angle(rng) / 2, roll = angle(rng);
    const glm::dmat4 m = glm::rotate(glm::dmat4(1), glm::radians(yaw), glm::dvec3{0, 1, 0}) *
                         glm::rotate(glm::dmat4(1), glm::radians(pitch), glm::dvec3{1, 0, 0}) *
                         glm::rotate(glm::dmat4(1), glm::radians(roll), glm::dvec3{0, 0, 1});
    const glm::dmat3 q = glm::mat3_cast(rotationFromAngles(yaw, pitch, roll));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(q[c][r], m[c][r], 1e-12) << yaw << " " << pitch << " " << roll;
  }
}

TEST(BoneRotation, zero_angles_give_what_glms_angle_axis_gives_bit_for_bit) {
  // rotationFromAngles skips sin and cos at a zero angle; this is the product it replaced.
  auto before = [](double yaw, double pitch, double roll) {
    return glm::normalize(glm::angleAxis(glm::radians(yaw), glm::dvec3{0, 1, 0}) *
                          glm::angleAxis(glm::radians(pitch), glm::dvec3{1, 0, 0}) *
                          glm::angleAxis(glm::radians(roll), glm::dvec3{0, 0, 1}));
  };
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> angle(-180, 180);
  const double some[] = {0.0, -0.0, 1e-320, 360, -90};
  for (int k = 0; k < 200; ++k) {
    double a[3] = {angle(rng), angle(rng), angle(rng)};
    for (int i = 0; i < 3; ++i)
      if (k >> i & 1) a[i] = some[(k / 8 + i) % 5];
    const glm::dquat now = rotationFromAngles(a[0], a[1], a[2]), then = before(a[0], a[1], a[2]);
    EXPECT_EQ(std::memcmp(&now, &then, sizeof now), 0) << a[0] << " " << a[1] << " " << a[2];
  }
}

TEST(BoneRotation, angles_come_back_from_their_rotation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-179.9, 180), pitch(-89.9, 89.9);
  for (int k = 0; k < 500; ++k) {
    const BoneAngles a{angle(rng), pitch(rng), angle(rng)};
    const BoneAngles b = anglesFromRotation(rotationFromAngles(a));
    EXPECT_NEAR(b.yaw, a.yaw, 1e-9);
    EXPECT_NEAR(b.pitch, a.pitch, 1e-9);
    EXPECT_NEAR(b.roll, a.roll, 1e-9);
  }
}

TEST(BoneRotation, angles_lie_in_their_documented_ranges) {
  // Yaw 270 is yaw -90; a pitch beyond 90 comes back as the same turn with yaw and roll flipped.
  const BoneAngles a = anglesFromRotation(rotationFromAngles(270, 0, 0));
  EXPECT_NEAR(a.yaw, -90, 1e-9);
  const BoneAngles b = anglesFromRotation(rotationFromAngles(180, 0, 180));
  EXPECT_GT(b.yaw, -180);
  EXPECT_LE(b.yaw, 180);
  const BoneAngles c = anglesFromRotation(rotationFromAngles(10, 120, 20));
  EXPECT_LE(std::abs(c.pitch), 90);
  EXPECT_NEAR(c.pitch, 60, 1e-9);
  expectSameRotation(rotationFromAngles(c), rotationFromAngles(10, 120, 20), 1e-12, "pitch past 90");
}

TEST(BoneRotation, gimbal_lock_gives_the_turn_to_yaw_and_keeps_the_rotation) {
  // At pitch +90 the roll axis lines up with the yaw axis, reversed: Y(a) X(90) Z(c) = Y(a - c) X(90);
  // at pitch -90 they line up: Y(a + c) X(-90).
  const BoneAngles up = anglesFromRotation(rotationFromAngles(30, 90, 20));
  EXPECT_NEAR(up.pitch, 90, 1e-9);
  EXPECT_EQ(up.roll, 0);
  EXPECT_NEAR(up.yaw, 10, 1e-6);
  expectSameRotation(rotationFromAngles(up), rotationFromAngles(30, 90, 20), 1e-9, "pitch +90");

  const BoneAngles down = anglesFromRotation(rotationFromAngles(30, -90, 20));
  EXPECT_NEAR(down.pitch, -90, 1e-9);
  EXPECT_EQ(down.roll, 0);
  EXPECT_NEAR(down.yaw, 50, 1e-6);
  expectSameRotation(rotationFromAngles(down), rotationFromAngles(30, -90, 20), 1e-9, "pitch -90");
}

TEST(BoneRotation, rotations_near_gimbal_lock_come_back_exactly) {
  for (double pitch : {89.9, 89.99999, 89.9999999, 90 - 1e-10, -89.99999, -90 + 1e-10}) {
    const glm::dquat q = rotationFromAngles(40, pitch, -25);
    expectSameRotation(rotationFromAngles(anglesFromRotation(q)), q, 1e-9, "pitch " + std::to_string(pitch));
  }
}

TEST(BoneRotation, unit_rotations_are_finite_and_of_length_one) {
  EXPECT_TRUE(isUnitRotation(rotationFromAngles(12, 34, 56)));
  EXPECT_FALSE(isUnitRotation(glm::dquat{2, 0, 0, 0}));
  EXPECT_FALSE(isUnitRotation(glm::dquat{NAN, 0, 0, 0}));
}

}  // namespace
}  // namespace ink
