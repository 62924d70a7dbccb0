// Chains of any length by cyclic coordinate descent: on reachable targets, straight at
// unreachable ones, within their joint limits always.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/rig/inverse_kinematics.hpp"
#include "native_tests/rig/rig_fixtures.hpp"

namespace ink {
namespace {

using test::headOf;
using test::tailOf;

std::vector<double> lengthsOf(int bones) {
  std::vector<double> l;
  for (int k = 0; k < bones; ++k) l.push_back(20 + 7 * ((k * 5) % 4));  // 20, 27, 34, 41, 20, ...
  return l;
}

double reachOf(const std::vector<double>& l) {
  double r = 0;
  for (double v : l) r += v;
  return r;
}

class ChainIk : public ::testing::TestWithParam<int> {};

TEST_P(ChainIk, reaches_random_reachable_targets_within_a_hundredth_of_a_pixel) {
  const int bones = GetParam();
  const Skeleton s = test::limb(lengthsOf(bones), {10, 20, 0});
  const IkChain chain = chainEndingAt(s, std::size_t(bones - 1), std::size_t(bones));
  ASSERT_EQ(chain.size(), std::size_t(bones));
  std::mt19937 rng(100 + bones);
  int sweeps = 0;
  for (int k = 0; k < 100; ++k) {
    const glm::dvec3 target = tailOf(s, test::randomPose(s.bones.size(), rng), s.bones.size() - 1);
    std::vector<glm::dquat> pose = test::restPose(s);
    const Result<IkReach> r = solveChain(s, pose, chain, target);
    EXPECT_TRUE(r.value().reached) << bones << " bones, target " << k << ": " << r.value().distance << " px off";
    EXPECT_LT(glm::length(tailOf(s, pose, s.bones.size() - 1) - target), 0.01) << "by forward kinematics";
    sweeps += r.value().iterations;
  }
  RecordProperty("mean_sweeps", std::to_string(sweeps / 100.0));
}

TEST_P(ChainIk, reaches_targets_near_full_extension_from_a_bent_start) {
  // Targets from poses within 10 degrees of straight: where plain descent takes hundreds of sweeps.
  const int bones = GetParam();
  const Skeleton s = test::limb(lengthsOf(bones), {10, 20, 0});
  const IkChain chain = chainEndingAt(s, std::size_t(bones - 1), std::size_t(bones));
  std::mt19937 rng(200 + bones);
  for (int k = 0; k < 100; ++k) {
    const glm::dvec3 target = tailOf(s, test::randomPose(s.bones.size(), rng, 10), s.bones.size() - 1);
    std::vector<glm::dquat> pose = test::randomPose(s.bones.size(), rng, 40);
    const Result<IkReach> r = solveChain(s, pose, chain, target);
    EXPECT_TRUE(r.value().reached) << bones << " bones, target " << k << ": " << r.value().distance << " px off";
    EXPECT_LT(glm::length(tailOf(s, pose, s.bones.size() - 1) - target), 0.01) << "by forward kinematics";
    EXPECT_LE(r.value().iterations, 8) << "a few sweeps";
  }
}

INSTANTIATE_TEST_SUITE_P(Bones, ChainIk, ::testing::Values(2, 3, 4, 6));

TEST(ChainIkLimits, out_of_reach_the_chain_points_straight_at_the_target) {
  const std::vector<double> lengths = lengthsOf(4);
  const Skeleton s = test::limb(lengths, {10, 20, 0});
  std::mt19937 rng(9);
  std::vector<glm::dquat> pose = test::randomPose(4, rng);
  const glm::dvec3 root{10, 20, 0}, target = root + glm::dvec3{-100, 150, 60};
  const Result<IkReach> r = solveChain(s, pose, chainEndingAt(s, 3, 4), target);
  EXPECT_FALSE(r.value().reached);
  EXPECT_NEAR(r.value().distance, glm::length(target - root) - reachOf(lengths), 1e-9) << "|target| - reach";
  const glm::dvec3 towards = glm::normalize(target - root);
  double along = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    along += lengths[i];
    EXPECT_LT(glm::length(tailOf(s, pose, i) - (root + along * towards)), 1e-9) << "joint " << i << " on the line";
  }
}

TEST(ChainIkLimits, never_exceeds_the_limits_of_any_joint) {
  Skeleton s = test::limb(lengthsOf(4), {0, 0, 0});
  for (Bone& b : s.bones) b.limits = {true, -30, 45, -20, 25, -60, 35};
  std::mt19937 rng(21);
  for (int k = 0; k < 50; ++k) {
    const glm::dvec3 target = tailOf(s, test::randomPose(4, rng, 180), 3);
    std::vector<glm::dquat> pose = test::restPose(s);
    solveChain(s, pose, chainEndingAt(s, 3, 4), target);
    for (const glm::dquat& q : pose) {
      const BoneAngles a = anglesFromRotation(q);
      EXPECT_GE(a.yaw, -30 - 1e-9);
      EXPECT_LE(a.yaw, 45 + 1e-9);
      EXPECT_GE(a.pitch, -20 - 1e-9);
      EXPECT_LE(a.pitch, 25 + 1e-9);
      EXPECT_GE(a.roll, -60 - 1e-9);
      EXPECT_LE(a.roll, 35 + 1e-9);
    }
  }
}

TEST(ChainIkLimits, reaches_targets_within_the_limits_and_reports_those_beyond_them) {
  Skeleton s = test::limb(lengthsOf(3), {0, 0, 0});
  for (Bone& b : s.bones) b.limits = {true, -10, 10, -10, 10, -10, 10};
  const IkChain chain = chainEndingAt(s, 2, 3);
  // Where a pose inside the limits puts the end is reachable...
  std::vector<glm::dquat> pose = test::restPose(s);
  const glm::dvec3 near = tailOf(s, {rotationFromAngles(5, -4, 8), rotationFromAngles(-6, 3, 7), rotationFromAngles(2, 8, -9)}, 2);
  EXPECT_TRUE(solveChain(s, pose, chain, near, 200).value().reached);
  // ...behind the root is not, however long it tries.
  pose = test::restPose(s);
  const Result<IkReach> r = solveChain(s, pose, chain, {-40, 10, 0}, 200);
  EXPECT_FALSE(r.value().reached);
  EXPECT_GT(r.value().distance, 40);
  EXPECT_NEAR(r.value().distance, glm::length(tailOf(s, pose, 2) - glm::dvec3{-40, 10, 0}), 1e-9);
}

TEST(ChainIkLimits, a_chain_hanging_from_a_posed_parent_solves_in_model_space) {
  const Skeleton s = test::limb({50, 30, 30, 20});
  std::vector<glm::dquat> pose = test::restPose(s);
  pose[0] = rotationFromAngles(-30, 15, 60);
  const IkChain chain = chainEndingAt(s, 3, 3);
  ASSERT_EQ(chain, (IkChain{1, 2, 3}));
  const glm::dvec3 target = headOf(s, pose, 1) + glm::dvec3{25, -30, 20};
  EXPECT_TRUE(solveChain(s, pose, chain, target).value().reached);
  EXPECT_LT(glm::length(tailOf(s, pose, 3) - target), 0.01);
  EXPECT_EQ(pose[0], rotationFromAngles(-30, 15, 60));
}

TEST(ChainIkLimits, a_target_already_reached_takes_no_sweep) {
  const Skeleton s = test::limb(lengthsOf(3));
  std::vector<glm::dquat> pose = test::restPose(s);
  const Result<IkReach> r = solveChain(s, pose, chainEndingAt(s, 2, 3), tailOf(s, pose, 2));
  EXPECT_TRUE(r.value().reached);
  EXPECT_EQ(r.value().iterations, 0);
  EXPECT_EQ(pose, test::restPose(s));
}

TEST(ChainIkLimits, chain_ending_at_walks_up_the_parents) {
  Skeleton s = test::limb({10, 10, 10, 10});
  EXPECT_EQ(chainEndingAt(s, 3, 2), (IkChain{2, 3}));
  EXPECT_EQ(chainEndingAt(s, 2, 10), (IkChain{0, 1, 2})) << "fewer when the hierarchy is shorter";
  EXPECT_TRUE(chainEndingAt(s, 3, 0).empty());
  EXPECT_TRUE(chainEndingAt(s, 9, 2).empty());
}

TEST(ChainIkLimits, refuses_a_chain_that_is_not_parent_to_child) {
  const Skeleton s = test::limb(lengthsOf(3));
  std::vector<glm::dquat> pose = test::restPose(s);
  for (const IkChain& chain : {IkChain{}, IkChain{0, 2}, IkChain{2, 1}, IkChain{0, 1, 5}}) {
    const Result<IkReach> r = solveChain(s, pose, chain, {10, 10, 0});
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(pose, test::restPose(s));
}

}  // namespace
}  // namespace ink
