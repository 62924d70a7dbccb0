// The analytic two-bone limb: on the target when it can be, bending towards the pole, straight
// beyond reach, folded too close, and never past its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/rig/inverse_kinematics.hpp"
#include "native_tests/rig/rig_fixtures.hpp"

namespace ink {
namespace {

using test::headOf;
using test::tailOf;

// Shoulder at (100, 50, 0); upper arm 40 px, forearm 30 px: reach 70, folds down to 10.
struct Arm {
  Skeleton skeleton = test::limb({40, 30}, {100, 50, 0});
  IkChain chain = chainEndingAt(skeleton, 1, 2);
  std::vector<glm::dquat> pose = test::restPose(skeleton);
  glm::dvec3 shoulder{100, 50, 0};
  glm::dvec3 elbow() const { return headOf(skeleton, pose, 1); }
  glm::dvec3 hand() const { return tailOf(skeleton, pose, 1); }
};

TEST(TwoBoneIk, reaches_random_reachable_targets_within_a_hundredth_of_a_pixel) {
  Arm arm;
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    // A target the arm can reach: where a random pose puts the hand.
    const glm::dvec3 target = tailOf(arm.skeleton, test::randomPose(2, rng), 1);
    const glm::dvec3 pole = arm.shoulder + glm::dvec3{0, -100, 20};
    const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, pole);
    EXPECT_TRUE(r.value().reached) << k;
    EXPECT_LT(glm::length(arm.hand() - target), 0.01) << "checked by forward kinematics, target " << k;
    EXPECT_NEAR(r.value().distance, glm::length(arm.hand() - target), 1e-9);
    EXPECT_EQ(r.value().iterations, 1);
  }
}

TEST(TwoBoneIk, the_elbow_bends_towards_the_pole_in_the_plane_through_shoulder_target_and_pole) {
  const glm::dvec3 target{150, 50, 0};  // 50 px straight on: the elbow must leave the line
  for (const glm::dvec3 side : {glm::dvec3{0, -1, 0}, glm::dvec3{0, 1, 0}, glm::dvec3{0, 0, -1},
                                glm::normalize(glm::dvec3{0, 1, 1})}) {
    Arm arm;
    const glm::dvec3 pole = glm::dvec3{125, 50, 0} + 80.0 * side;
    ASSERT_TRUE(solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, pole).value().reached);
    const glm::dvec3 e = arm.elbow() - arm.shoulder;
    EXPECT_GT(glm::dot(e, side), 10) << "the elbow is on the pole's side";
    const glm::dvec3 normal = glm::cross(target - arm.shoulder, pole - arm.shoulder);
    EXPECT_NEAR(glm::dot(e, glm::normalize(normal)), 0, 1e-9) << "and in the plane";
    EXPECT_NEAR(glm::length(e), 40, 1e-9) << "the upper arm keeps its length";
  }
}

TEST(TwoBoneIk, exactly_at_full_reach_the_arm_is_straight_and_on_the_target) {
  Arm arm;
  const glm::dvec3 direction = glm::normalize(glm::dvec3{3, -4, 2});
  const glm::dvec3 target = arm.shoulder + 70.0 * direction;
  const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, {0, 0, 0});
  EXPECT_TRUE(r.value().reached);
  EXPECT_LT(r.value().distance, 1e-9);
  EXPECT_LT(glm::length(arm.elbow() - (arm.shoulder + 40.0 * direction)), 1e-9);
}

TEST(TwoBoneIk, out_of_reach_the_arm_points_straight_at_the_target) {
  Arm arm;
  arm.pose[1] = rotationFromAngles(0, 0, 70);  // bent to start with
  const glm::dvec3 target = arm.shoulder + glm::dvec3{-60, 80, 0};  // 100 px away
  const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, {100, 0, 0});
  EXPECT_FALSE(r.value().reached);
  EXPECT_NEAR(r.value().distance, 100 - 70, 1e-9) << "|target| - reach";
  const glm::dvec3 towards = glm::normalize(target - arm.shoulder);
  EXPECT_LT(glm::length(arm.elbow() - (arm.shoulder + 40.0 * towards)), 1e-9);
  EXPECT_LT(glm::length(arm.hand() - (arm.shoulder + 70.0 * towards)), 1e-9);
}

TEST(TwoBoneIk, too_close_the_arm_folds_as_far_as_it_goes) {
  Arm arm;
  const glm::dvec3 towards = glm::normalize(glm::dvec3{1, 1, 0});
  const glm::dvec3 target = arm.shoulder + 4.0 * towards;  // nearer than 40 - 30
  const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, {0, 0, 0});
  EXPECT_FALSE(r.value().reached);
  EXPECT_NEAR(r.value().distance, 10 - 4, 1e-9) << "the hand stops 10 px out, on the line to the target";
  EXPECT_LT(glm::length(arm.hand() - (arm.shoulder + 10.0 * towards)), 1e-9);
}

TEST(TwoBoneIk, a_pole_on_the_line_keeps_the_bend_the_arm_has) {
  // Forearm turned down (roll is clockwise on screen): the elbow sits above the line from the
  // shoulder to the hand, and stays on that side; turned up, below.
  for (const double roll : {40.0, -40.0}) {
    Arm arm;
    arm.pose[1] = rotationFromAngles(0, 0, roll);
    const glm::dvec3 target{150, 50, 0};
    const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, {200, 50, 0});
    EXPECT_TRUE(r.value().reached);
    if (roll > 0) EXPECT_LT(arm.elbow().y, 40) << "still bent the same way";
    else EXPECT_GT(arm.elbow().y, 60) << "still bent the same way";
  }
}

TEST(TwoBoneIk, a_straight_arm_with_a_pole_on_the_line_bends_up_the_picture_the_same_each_time) {
  Arm first, second;
  const glm::dvec3 target{150, 50, 0}, pole{125, 50, 0};
  ASSERT_TRUE(solveTwoBone(first.skeleton, first.pose, first.chain, target, pole).value().reached);
  ASSERT_TRUE(solveTwoBone(second.skeleton, second.pose, second.chain, target, pole).value().reached);
  EXPECT_LT(first.elbow().y, 40) << "up on the screen (-y)";
  EXPECT_NEAR(first.elbow().z, 0, 1e-9) << "in the picture plane";
  EXPECT_EQ(first.elbow(), second.elbow());
}

TEST(TwoBoneIk, never_exceeds_the_limits_and_says_so_when_they_forbid_the_target) {
  Arm arm;
  // The forearm may bend only 20 degrees either way: the target folded back is out of bounds.
  arm.skeleton.bones[1].limits = {true, -20, 20, -20, 20, -20, 20};
  const glm::dvec3 target = arm.shoulder + glm::dvec3{15, 0, 0};
  const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, arm.chain, target, arm.shoulder + glm::dvec3{20, -50, 0});
  EXPECT_FALSE(r.value().reached);
  EXPECT_GT(r.value().distance, 1);
  EXPECT_NEAR(r.value().distance, glm::length(arm.hand() - target), 1e-9);
  const BoneAngles a = anglesFromRotation(arm.pose[1]);
  for (double v : {a.yaw, a.pitch, a.roll}) EXPECT_LE(std::abs(v), 20 + 1e-9);
}

TEST(TwoBoneIk, works_for_an_arm_hanging_from_a_posed_body) {
  Skeleton s = test::limb({60, 40, 30}, {0, 0, 0});
  std::vector<glm::dquat> pose = test::restPose(s);
  pose[0] = rotationFromAngles(30, 20, 45);  // the body, not in the chain
  const IkChain chain = chainEndingAt(s, 2, 2);
  ASSERT_EQ(chain, (IkChain{1, 2}));
  const glm::dvec3 shoulder = headOf(s, pose, 1);
  const glm::dvec3 target = shoulder + glm::dvec3{20, 30, -25};
  EXPECT_TRUE(solveTwoBone(s, pose, chain, target, shoulder + glm::dvec3{0, 0, 50}).value().reached);
  EXPECT_LT(glm::length(tailOf(s, pose, 2) - target), 0.01);
  EXPECT_EQ(pose[0], rotationFromAngles(30, 20, 45)) << "the body stays as posed";
}

TEST(TwoBoneIk, refuses_chains_that_are_not_a_two_bone_limb_and_targets_that_are_not_numbers) {
  Arm arm;
  const std::vector<glm::dquat> before = arm.pose;
  for (const IkChain& chain : {IkChain{0}, IkChain{1, 0}, IkChain{0, 7}}) {
    const Result<IkReach> r = solveTwoBone(arm.skeleton, arm.pose, chain, {120, 60, 0}, {0, 0, 0});
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_FALSE(solveTwoBone(arm.skeleton, arm.pose, arm.chain, {NAN, 0, 0}, {0, 0, 0}).ok());
  EXPECT_EQ(arm.pose, before);
}

}  // namespace
}  // namespace ink
