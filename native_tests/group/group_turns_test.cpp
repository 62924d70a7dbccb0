// Posing a hierarchy of groups: turns compose down the hierarchy about anchors carried by the
// parent; points in no group stay where they are.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/group/group_turns.hpp"
#include "core/group/point_selection.hpp"
#include "native_tests/group/group_drawing.hpp"

namespace ink {
namespace {

using test::straightCurve;

// An arm along +x: shoulder at 0, elbow at 30, wrist at 60, fingertip at 90 (one segment each,
// control points every 10 px), and a body curve in no group.
struct Arm {
  std::vector<Stroke> drawing = {straightCurve("arm", {{0, 0}, {30, 0}, {60, 0}, {90, 0}}),
                                 straightCurve("body", {{0, 10}, {0, 80}})};
  // The upper arm holds the whole arm; the forearm the elbow on; the hand the wrist on.
  std::vector<PointGroup> groups = {
      {"g1", "upper arm", {{"arm", 0, 1}}, "", {0, 0}},
      {"g2", "forearm", {{"arm", 1 / 3.0, 1}}, "g1", {30, 0}},
      {"g3", "hand", {{"arm", 2 / 3.0, 1}}, "g2", {60, 0}},
  };
};

Vec2 turned(Vec2 p, double degrees, Vec2 about) {
  double r = degrees * M_PI / 180, c = std::cos(r), s = std::sin(r);
  Vec2 d = p - about;
  return about + Vec2{c * d.x - s * d.y, s * d.x + c * d.y};
}

void expectNear(Vec2 a, Vec2 b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-9) << what;
  EXPECT_NEAR(a.y, b.y, 1e-9) << what;
}

TEST(GroupPose, turns_compose_down_the_hierarchy_about_the_carried_anchors) {
  Arm arm;
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g1", 30}, {"g2", 20}});
  const std::vector<Vec2>& p = posed[0].path.points;
  // By hand: the elbow turns 30 about the shoulder to (30cos30, 30sin30); the forearm turns a
  // further 20 about that elbow, so the wrist and hand point 50 degrees from +x out of it.
  const Vec2 elbow{30 * std::cos(M_PI / 6), 30 * std::sin(M_PI / 6)};
  const Vec2 dir50{std::cos(50 * M_PI / 180), std::sin(50 * M_PI / 180)};
  expectNear(p[0], {0, 0}, "shoulder");
  expectNear(p[1], turned({10, 0}, 30, {0, 0}), "upper arm handle");
  expectNear(p[3], elbow, "elbow");
  expectNear(p[6], elbow + 30.0 * dir50, "wrist");
  expectNear(p[9], elbow + 60.0 * dir50, "fingertip");
  expectNear(p[8], elbow + 50.0 * dir50, "hand handle");
}

TEST(GroupPose, the_hand_turns_about_the_wrist_where_the_forearm_carried_it) {
  Arm arm;
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g2", 90}, {"g3", -90}});
  const std::vector<Vec2>& p = posed[0].path.points;
  // Forearm straight down from the elbow: wrist at (30, 30); the hand turned back to +x.
  expectNear(p[3], {30, 0}, "elbow stays");
  expectNear(p[6], {30, 30}, "wrist");
  expectNear(p[9], {60, 30}, "fingertip");
  expectNear(p[2], {20, 0}, "upper arm unmoved");
}

TEST(GroupPose, points_in_no_group_stay_exactly) {
  Arm arm;
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g1", 33}, {"g2", -12}, {"g3", 71}});
  EXPECT_EQ(posed[1], arm.drawing[1]);
  EXPECT_NE(posed[0].path.points, arm.drawing[0].path.points);
  EXPECT_EQ(posed[0].path.widths, arm.drawing[0].path.widths);
}

TEST(GroupPose, zero_angles_leave_the_drawing_bit_identical) {
  Arm arm;
  // Points away from the anchors, where a turn by 0 through sin and cos could round.
  arm.drawing[0] = straightCurve("arm", {{0.1, 0.3}, {30.7, 1e-3}, {60.123456789, 0.2}, {90.9, 0.7}});
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g1", 0}, {"g2", 0}, {"g3", 360}});
  ASSERT_EQ(posed.size(), arm.drawing.size());
  for (std::size_t i = 0; i < posed[0].path.points.size(); ++i)
    EXPECT_EQ(std::memcmp(&posed[0].path.points[i], &arm.drawing[0].path.points[i], sizeof(Vec2)), 0) << i;
  EXPECT_EQ(posed, arm.drawing);
}

TEST(GroupPose, the_deepest_group_moves_a_point_listed_in_any_order) {
  Arm arm;
  std::vector<PointGroup> reversed(arm.groups.rbegin(), arm.groups.rend());
  std::vector<Stroke> a = arm.drawing, b = arm.drawing;
  turnGroups(a, arm.groups, {{"g1", 30}, {"g2", 20}, {"g3", 10}});
  turnGroups(b, reversed, {{"g1", 30}, {"g2", 20}, {"g3", 10}});
  EXPECT_EQ(a, b);
}

TEST(GroupPose, cycles_and_missing_parents_are_roots) {
  Arm arm;
  // g1 and g2 hang from each other; g3 from a group that does not exist. All three are roots,
  // so none is deeper: each keeps only its own points here (upper arm x <= 20, forearm
  // 30..50, hand 60..90).
  arm.groups[0].parentId = "g2";
  arm.groups[2].parentId = "nobody";
  arm.groups[0].spans = {{"arm", 0, 2 / 9.0}};
  arm.groups[1].spans = {{"arm", 1 / 3.0, 5 / 9.0}};
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g1", 30}, {"g2", 90}, {"g3", 90}});
  const std::vector<Vec2>& p = posed[0].path.points;
  // g2 a root: the elbow point turns 90 about (30, 0) only, i.e. stays; x=40 goes to (30, 10).
  expectNear(p[3], {30, 0}, "elbow");
  expectNear(p[4], {30, 10}, "forearm handle");
  // g3 a root: the fingertip turns 90 about the wrist (60, 0).
  expectNear(p[9], {60, 30}, "fingertip");
  // g1's own points (before the elbow) turn 30 about the shoulder.
  expectNear(p[2], turned({20, 0}, 30, {0, 0}), "upper arm");
}

TEST(GroupPose, a_group_hanging_from_itself_is_a_root) {
  Arm arm;
  arm.groups = {{"g1", "loop", {{"arm", 0, 1}}, "g1", {0, 0}}};
  std::vector<Stroke> posed = arm.drawing;
  turnGroups(posed, arm.groups, {{"g1", 90}});
  expectNear(posed[0].path.points[9], {0, 90}, "fingertip");
}

}  // namespace
}  // namespace ink
