// Forward kinematics: frame = parent frame * translate(head) * rotate(rest * pose), by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rig/bone_rotation.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "native_tests/rig/rig_fixtures.hpp"

namespace ink {
namespace {

void expectNearPoint(glm::dvec3 a, glm::dvec3 b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-9) << what;
  EXPECT_NEAR(a.y, b.y, 1e-9) << what;
  EXPECT_NEAR(a.z, b.z, 1e-9) << what;
}

// An arm: the upper arm's head at (10, 20, 0), resting rolled 30 degrees (clockwise on screen,
// down and to the right), 40 px; the forearm from its tail, 30 px, resting straight on.
Skeleton restingArm() {
  Skeleton s = test::limb({40, 30}, {10, 20, 0});
  s.bones[0].rest = rotationFromAngles(0, 0, 30);
  return s;
}

TEST(ForwardKinematics, rest_frames_follow_the_rest_rotations) {
  const std::vector<BoneFrame> f = restFrames(restingArm());
  // Upper tail = (10, 20, 0) + 40 (cos 30, sin 30, 0) = (10 + 34.641, 20 + 20, 0).
  expectNearPoint(f[0].head, {10, 20, 0}, "shoulder");
  expectNearPoint(f[0].tail, {10 + 40 * std::sqrt(3.0) / 2, 40, 0}, "elbow");
  // The forearm inherits the roll: elbow + 30 (cos 30, sin 30, 0) = (10 + 60.622, 40 + 15, 0).
  expectNearPoint(f[1].head, f[0].tail, "the forearm hangs from the elbow");
  expectNearPoint(f[1].tail, {10 + 70 * std::sqrt(3.0) / 2, 55, 0}, "wrist");
}

TEST(ForwardKinematics, a_yawed_forearm_points_towards_the_viewer) {
  const Skeleton s = restingArm();
  std::vector<BoneFrame> f;
  boneFrames(s, {glm::dquat{1, 0, 0, 0}, rotationFromAngles(90, 0, 0)}, f);
  // Yaw 90 takes +z to +x, so the forearm's +x goes to -z (towards the viewer); the upper arm's
  // roll about z leaves -z alone: wrist = elbow + 30 (0, 0, -1) = (44.641, 40, -30).
  expectNearPoint(f[1].head, {10 + 40 * std::sqrt(3.0) / 2, 40, 0}, "elbow");
  expectNearPoint(f[1].tail, {10 + 40 * std::sqrt(3.0) / 2, 40, -30}, "wrist");
  expectNearPoint(f[1].rotation * glm::dvec3{0, 1, 0}, {-0.5, std::sqrt(3.0) / 2, 0}, "the forearm's y keeps the roll");
}

TEST(ForwardKinematics, a_pose_turns_the_bone_after_its_rest_and_carries_its_children) {
  const Skeleton s = restingArm();
  std::vector<BoneFrame> f;
  // Upper arm posed roll 60 on top of rest 30: straight down, elbow = (10, 20 + 40, 0); the
  // forearm yawed 90 towards the viewer: wrist = (10, 60, -30).
  boneFrames(s, {rotationFromAngles(0, 0, 60), rotationFromAngles(90, 0, 0)}, f);
  expectNearPoint(f[0].tail, {10, 60, 0}, "elbow");
  expectNearPoint(f[1].tail, {10, 60, -30}, "wrist");
}

TEST(ForwardKinematics, a_head_off_the_parents_tail_moves_with_the_parent) {
  Skeleton s = test::limb({40, 30});
  s.bones[1].head = {20, 10, 0};  // halfway along the parent, 10 px below it
  std::vector<BoneFrame> f;
  // Parent rolled 90 (pointing down): its +x is (0,1,0), its +y is (-1,0,0); the child's head
  // at 20 (0,1,0) + 10 (-1,0,0) = (-10, 20, 0), its tail 30 px further down.
  boneFrames(s, {rotationFromAngles(0, 0, 90)}, f);
  expectNearPoint(f[1].head, {-10, 20, 0}, "head");
  expectNearPoint(f[1].tail, {-10, 50, 0}, "tail");
}

TEST(ForwardKinematics, pose_rotations_clamp_to_limits_and_skip_unknown_bones) {
  Skeleton s = restingArm();
  s.bones[1].limits = {true, -45, 45, -10, 10, -180, 180};
  const std::vector<glm::dquat> q = poseRotations(s, {{"b2", 90, 0, 0}, {"nope", 10, 0, 0}, {"b1", NAN, 0, 0}});
  ASSERT_EQ(q.size(), 2u);
  EXPECT_NEAR(anglesFromRotation(q[1]).yaw, 45, 1e-9);
  EXPECT_NEAR(std::abs(q[0].w), 1, 1e-15);
}

TEST(ForwardKinematics, pose_for_world_rotation_undoes_the_parent_and_the_rest) {
  const Skeleton s = restingArm();
  const glm::dquat parent = rotationFromAngles(20, 10, 30), world = rotationFromAngles(-40, 25, 5);
  const glm::dquat pose = poseForWorldRotation(s.bones[1], parent, world);
  const glm::dquat back = parent * s.bones[1].rest * pose;
  EXPECT_NEAR(std::abs(glm::dot(back, world)), 1, 1e-12);
}

}  // namespace
}  // namespace ink
