// Inverse kinematics of a group hierarchy: a chain of groups turns about its anchors so that a
// point its end group carries reaches a target, within the joint limits; joint limits also
// hold when the hierarchy is turned by keys (forward kinematics).
#include <gtest/gtest.h>

#include <cmath>

#include "core/group/group_limits.hpp"
#include "core/group/group_reach.hpp"
#include "native_tests/group/group_drawing.hpp"

namespace ink {
namespace {

// An arm along +x: shoulder at 0, elbow at 30, wrist at 60, fingertip at 90.
std::vector<PointGroup> arm() {
  return {
      {"g1", "upper arm", {{"arm", 0, 1}}, "", {0, 0}},
      {"g2", "forearm", {{"arm", 1 / 3.0, 1}}, "g1", {30, 0}},
      {"g3", "hand", {{"arm", 2 / 3.0, 1}}, "g2", {60, 0}},
  };
}

double angleOf(const GroupAngles& a, const std::string& id) {
  for (const auto& [g, v] : a)
    if (g == id) return v;
  return 0;
}

// Where the point carried by group `end` goes at `angles`: forward kinematics, the same motions
// turnGroups moves points by.
Vec2 carried(const std::vector<PointGroup>& groups, const GroupAngles& angles, std::size_t end, Vec2 p) {
  return groupMotions(groups, angles)[end].apply(p);
}

bool finite(const GroupAngles& a) {
  for (const auto& [g, v] : a)
    if (!std::isfinite(v)) return false;
  return true;
}

TEST(GroupChain, runs_from_the_root_to_the_end_or_as_many_as_asked) {
  const auto groups = arm();
  EXPECT_EQ(groupChainEndingAt(groups, 2, 0), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(groupChainEndingAt(groups, 2, 2), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(groupChainEndingAt(groups, 1, 9), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(groupChainEndingAt(groups, 7, 0).empty());
}

TEST(GroupReach, a_two_group_arm_puts_the_wrist_on_a_reachable_target_keeping_its_bend) {
  const auto groups = arm();
  GroupAngles angles{{"g2", 10}};  // bent a little clockwise at the elbow
  const Vec2 target{20, 40};      // 44.7 px from the shoulder: within 0..60
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 1, 0), {60, 0}, target);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.value().reached);
  const Vec2 wrist = carried(groups, angles, 1, {60, 0});
  EXPECT_NEAR(glm::distance(wrist, target), 0, 0.01);
  EXPECT_GT(angleOf(angles, "g2"), 0) << "the elbow still bends the way it bent";
  EXPECT_EQ(angleOf(angles, "g3"), 0) << "the hand below the chain is not turned";
}

TEST(GroupReach, a_chain_of_three_reaches_a_target_near_full_extension) {
  const auto groups = arm();
  GroupAngles angles;
  const Vec2 target{10, 88};  // 88.6 px from the shoulder: reach 90
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 2, 0), {90, 0}, target);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value().reached) << r.value().distance << " after " << r.value().sweeps << " sweeps: "
                                 << angleOf(angles, "g1") << " " << angleOf(angles, "g2") << " " << angleOf(angles, "g3");
  EXPECT_NEAR(glm::distance(carried(groups, angles, 2, {90, 0}), target), 0, 0.01);
}

TEST(GroupReach, out_of_reach_the_chain_points_straight_at_the_target_and_stays_finite) {
  const auto groups = arm();
  GroupAngles angles{{"g2", 40}};
  const Vec2 target{0, 500};
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 1, 0), {60, 0}, target);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value().reached);
  EXPECT_NEAR(r.value().distance, 440, 0.01);  // straight: the wrist 60 px down from the shoulder
  EXPECT_TRUE(finite(angles));
  const Vec2 wrist = carried(groups, angles, 1, {60, 0});
  EXPECT_NEAR(wrist.x, 0, 0.01);
  EXPECT_NEAR(wrist.y, 60, 0.01);
}

TEST(GroupReach, joint_limits_hold_and_the_point_gets_as_near_as_they_allow) {
  auto groups = arm();
  groups[1].limits = {true, 0, 45};   // the elbow bends clockwise up to 45 only
  groups[0].limits = {true, -20, 20};
  GroupAngles angles;
  // Straight down needs the shoulder at 90: beyond its limit.
  const Vec2 target{0, 60};
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 1, 0), {60, 0}, target);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value().reached);
  EXPECT_GE(angleOf(angles, "g1"), -20 - 1e-9);
  EXPECT_LE(angleOf(angles, "g1"), 20 + 1e-9);
  EXPECT_GE(angleOf(angles, "g2"), -1e-9);
  EXPECT_LE(angleOf(angles, "g2"), 45 + 1e-9);
  // The nearest the limits allow: shoulder at 20 and elbow at 45 (the wrist 65 degrees round).
  const Vec2 best = carried(groups, {{"g1", 20}, {"g2", 45}}, 1, {60, 0});
  EXPECT_NEAR(r.value().distance, glm::distance(best, target), 0.5);
}

TEST(GroupReach, one_group_turns_alone_about_its_anchor) {
  const auto groups = arm();
  GroupAngles angles{{"g1", 5}};
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 2, 1), {90, 0}, {60, 30});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(angleOf(angles, "g1"), 5) << "above the chain: untouched";
  EXPECT_EQ(angleOf(angles, "g2"), 0);
  // The hand turns about the wrist (60, 0) carried by the upper arm's 5 degrees, to point at the target.
  const Vec2 wrist = carried(groups, angles, 1, {60, 0});
  const Vec2 tip = carried(groups, angles, 2, {90, 0});
  const Vec2 want = Vec2{60, 30} - wrist, got = tip - wrist;
  EXPECT_NEAR(cross(want, got), 0, 1e-6 * glm::length(want) * glm::length(got));
  EXPECT_GT(glm::dot(want, got), 0);
}

TEST(GroupReach, a_point_on_every_anchor_cannot_move_and_nothing_turns) {
  auto groups = arm();
  for (PointGroup& g : groups) g.anchor = {30, 0};  // degenerate: every anchor in one place
  GroupAngles angles{{"g1", 0}};
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 2, 0), {30, 0}, {0, 80});
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value().reached);
  EXPECT_NEAR(r.value().distance, glm::distance(Vec2{30, 0}, Vec2{0, 80}), 1e-9);
  EXPECT_TRUE(finite(angles));
  for (const auto& [g, v] : angles) EXPECT_EQ(std::fmod(v, 360.0), 0) << g;
}

TEST(GroupReach, anchors_in_one_place_still_aim_the_point_without_nan) {
  auto groups = arm();
  groups[1].anchor = groups[0].anchor;  // upper arm of no length
  GroupAngles angles;
  Result<GroupReach> r = reachWithGroups(groups, angles, groupChainEndingAt(groups, 1, 0), {60, 0}, {0, 60});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(finite(angles));
  EXPECT_TRUE(r.value().reached) << r.value().distance;  // a 60 px lever about the shoulder reaches (0, 60)
}

TEST(GroupReach, refuses_what_is_not_a_chain_or_not_a_point_and_leaves_the_angles) {
  const auto groups = arm();
  GroupAngles angles{{"g1", 12}};
  const GroupAngles before = angles;
  EXPECT_FALSE(reachWithGroups(groups, angles, {}, {60, 0}, {0, 60}).ok());
  EXPECT_FALSE(reachWithGroups(groups, angles, {0, 2}, {60, 0}, {0, 60}).ok()) << "g3 does not hang from g1";
  EXPECT_FALSE(reachWithGroups(groups, angles, {0, 9}, {60, 0}, {0, 60}).ok());
  EXPECT_FALSE(reachWithGroups(groups, angles, {0, 1}, {60, 0}, {NAN, 60}).ok());
  EXPECT_FALSE(reachWithGroups(groups, angles, {0, 1}, {INFINITY, 0}, {0, 60}).ok());
  EXPECT_EQ(angles, before);
}

TEST(GroupLimits, an_angle_goes_to_its_equivalent_in_range_else_to_the_nearer_end) {
  const GroupLimits l{true, 90, 270};
  EXPECT_EQ(limitedAngle(l, -160), 200);
  EXPECT_EQ(limitedAngle(l, 100), 100);
  EXPECT_EQ(limitedAngle(l, 80), 90);
  EXPECT_EQ(limitedAngle(l, 290), 270);
  EXPECT_EQ(limitedAngle({true, -30, 30}, NAN), 0);
  EXPECT_EQ(limitedAngle({false, -30, 30}, 1000), 1000) << "off: any angle";
  EXPECT_EQ(groupLimitsProblem({true, -30, 30}), "");
  EXPECT_NE(groupLimitsProblem({true, 30, -30}), "");
  EXPECT_NE(groupLimitsProblem({true, NAN, 30}), "");
  EXPECT_NE(groupLimitsProblem({true, -1e9, 30}), "");
}

TEST(GroupLimits, keys_beyond_the_limits_turn_the_drawing_only_as_far_as_they_allow) {
  auto groups = arm();
  groups[1].limits = {true, -15, 15};
  std::vector<Stroke> drawing = {test::straightCurve("arm", {{0, 0}, {30, 0}, {60, 0}, {90, 0}})};
  std::vector<Stroke> limited = drawing, at15 = drawing;
  turnGroups(limited, groups, {{"g2", 80}});
  turnGroups(at15, groups, {{"g2", 15}});
  EXPECT_EQ(limited[0].path.points, at15[0].path.points);
  // Limits that leave out 0 turn the group even with no angle keyed.
  groups[1].limits = {true, 10, 20};
  EXPECT_TRUE(turnsAGroup(groups, {}));
  std::vector<Stroke> rest = drawing;
  turnGroups(rest, groups, {});
  EXPECT_NE(rest[0].path.points, drawing[0].path.points);
}

}  // namespace
}  // namespace ink
