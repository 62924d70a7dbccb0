// Inverse kinematics of a group hierarchy through the studio: a drag of a drawn point of the
// forearm group (the Pose tool in the camera view, or reachWithGroups) turns the upper arm and
// the forearm so the point follows, within their joint limits; the angles are keyed at the
// current frame, and one undo takes the whole reach back.
#include <gtest/gtest.h>

#include "core/commands/group_pose.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

// An arm drawn along +x in the model (shoulder 0, elbow 100, hand 200), one straight curve of two
// segments; the upper arm holds all of it, the forearm its second half, hung from the upper arm
// at the elbow. One instance, seen straight on by the camera.
const char* kArm = R"({"format":"inkbetween","version":7,"strokes":[],
 "models":[{"id":"m1","name":"arm","channels":[{"id":"yaw","name":"Y rotation","kind":"yaw","min":0,"max":360,"default":0},
   {"id":"pitch","name":"X rotation","kind":"pitch","min":-90,"max":90,"default":0}],
  "extremes":[{"id":"e2","coords":[0,0],"curves":[{"id":"s3","path":{
   "points":[0,0,33.333,0,66.667,0,100,0,133.333,0,166.667,0,200,0],"widths":[4,4,4,4,4,4,4],"alphas":[1,1,1,1,1,1,1]}}]}],
  "groups":[{"id":"g4","name":"upper arm","spans":[{"curve":"s3","from":0,"to":1}],"anchor":[0,0]},
            {"id":"g5","name":"forearm","spans":[{"curve":"s3","from":0.5,"to":1}],"parent":"g4","anchor":[100,0]}]}],
 "scene":{"instances":[{"id":"i6","model":"m1","position":[300,300,0],"orientation":[0,0,0]}],
  "camera":{"position":[0,0,-1000],"orientation":[0,0,0],"zoom":1}},
 "timeline":{"fps":24,"frameCount":48,"tracks":[]},"nextId":7})";

Vec2 handShown(const Studio& s, double frame) {
  Result<GroupPoseView> v = groupPoseViewAt(s.document(), "i6", frame);
  EXPECT_TRUE(v.ok()) << v.error();
  if (!v) return {NAN, NAN};
  return v.value().place(v.value().world[1].apply({200, 0}));
}

Vec2 elbowShown(const Studio& s, double frame) {
  Result<GroupPoseView> v = groupPoseViewAt(s.document(), "i6", frame);
  return v ? v.value().place(v.value().world[0].apply({100, 0})) : Vec2{NAN, NAN};
}

struct ArmStudio : ::testing::Test {
  Studio s;
  void SetUp() override {
    Result<> opened = s.openProject(kArm);
    ASSERT_TRUE(opened.ok()) << opened.error();
    ASSERT_TRUE(s.resize(800, 600, 1).ok());
    s.goToFrame(10);
    toCamera();
  }
  // The camera's picture at zoom 1 without pan: canvas CSS px are scene px.
  void toCamera() {
    s.setCameraView(true);
    ASSERT_TRUE(s.setView(0, 0, 1, 0).ok());
  }
  // The model's groups are edited in its extreme.
  void toModel() {
    ASSERT_TRUE(s.selectModel("m1").ok());
    ASSERT_TRUE(s.editExtreme("e2").ok());
  }
  double key(const std::string& group) { return keyOf(s, group); }
  static double keyOf(const Studio& st, const std::string& group) {
    for (const TrackInfo& t : st.timeline().tracks)
      if (t.property == "group:" + group)
        for (const auto& k : t.keys)
          if (k.frame == 10) return k.value;
    return NAN;
  }
};

TEST_F(ArmStudio, dragging_the_hand_turns_upper_arm_and_forearm_keys_both_and_one_undo_takes_both_back) {
  const Vec2 hand = handShown(s, 10), elbow = elbowShown(s, 10);
  ASSERT_TRUE(std::isfinite(hand.x));
  const double reach = glm::distance(hand, elbow) * 2;  // both segments the same length on screen
  const Vec2 shoulder = hand - Vec2{reach, 0};
  const Vec2 target = shoulder + Vec2{0.5 * reach, 0.6 * reach};  // reachable, below and in
  ASSERT_TRUE(s.setTool("pose").ok());
  ASSERT_TRUE(test::drag(s, hand, target).ok());
  EXPECT_NEAR(glm::distance(handShown(s, 10), target), 0, 0.05);
  EXPECT_TRUE(std::isfinite(key("g4")));
  EXPECT_TRUE(std::isfinite(key("g5")));
  EXPECT_NE(key("g5"), 0) << "the elbow bent";
  EXPECT_EQ(s.undoLabel(), "Reach with groups");
  ASSERT_TRUE(s.undo().ok());
  EXPECT_TRUE(s.timeline().tracks.empty()) << "one undo took back both groups' keys";
  EXPECT_NEAR(glm::distance(handShown(s, 10), hand), 0, 1e-6);
}

TEST_F(ArmStudio, joint_limits_hold_on_a_drag_and_on_a_typed_angle) {
  toModel();
  ASSERT_TRUE(s.setGroupLimits("g5", true, -20, 20).ok());
  toCamera();
  const Vec2 hand = handShown(s, 10), elbow = elbowShown(s, 10);
  const double reach = glm::distance(hand, elbow) * 2;
  const Vec2 shoulder = hand - Vec2{reach, 0};
  // Folding the hand back onto the shoulder needs the elbow at about 150: beyond its 20.
  ASSERT_TRUE(s.reachWithGroups("i6", hand.x, hand.y, shoulder.x + 0.2 * reach, shoulder.y + 0.1 * reach).ok());
  EXPECT_LE(std::abs(key("g5")), 20 + 1e-9);
  ASSERT_TRUE(s.setGroupAngle("i6", "g5", 75).ok());
  EXPECT_EQ(key("g5"), 20) << "a typed angle beyond the limit keys the limit";
}

TEST_F(ArmStudio, bad_limits_and_bad_chain_lengths_are_refused_and_change_nothing) {
  toModel();
  const std::vector<PointGroup> before = s.modelGroups("m1").value();
  EXPECT_EQ(s.setGroupLimits("g5", true, 30, -30).error(), "the least angle 30 is above the greatest -30");
  EXPECT_FALSE(s.setGroupLimits("g5", true, NAN, 30).ok());
  EXPECT_FALSE(s.setGroupLimits("g5", true, -1e9, 30).ok());
  EXPECT_FALSE(s.setGroupLimits("g99", true, -30, 30).ok());
  EXPECT_EQ(s.modelGroups("m1").value(), before);
  EXPECT_FALSE(s.setGroupChainLength(-1).ok());
  EXPECT_FALSE(s.setGroupChainLength(1.5).ok());
  EXPECT_FALSE(s.setGroupChainLength(NAN).ok());
  EXPECT_EQ(s.groupChainLength(), 0u);
  EXPECT_FALSE(s.reachWithGroups("i6", NAN, 0, 10, 10).ok());
  EXPECT_FALSE(s.reachWithGroups("i99", 0, 0, 10, 10).ok());
  EXPECT_EQ(s.reachWithGroups("i6", -500, -500, 10, 10).error(), "no point of a group is drawn there");
  EXPECT_TRUE(s.timeline().tracks.empty());
}

TEST_F(ArmStudio, a_chain_of_one_turns_only_the_forearm_about_the_elbow) {
  ASSERT_TRUE(s.setGroupChainLength(1).ok());
  const Vec2 hand = handShown(s, 10), elbow = elbowShown(s, 10);
  ASSERT_TRUE(s.reachWithGroups("i6", hand.x, hand.y, elbow.x, elbow.y + 50).ok());
  EXPECT_TRUE(std::isnan(key("g4"))) << "the upper arm is not keyed";
  EXPECT_NEAR(key("g5"), 90, 1e-6);
  EXPECT_NEAR(glm::distance(elbowShown(s, 10), elbow), 0, 1e-9);
}

TEST_F(ArmStudio, limits_survive_save_and_reload_with_the_keys) {
  toModel();
  ASSERT_TRUE(s.setGroupLimits("g5", true, -45, 30.5).ok());
  toCamera();
  const Vec2 hand = handShown(s, 10);
  ASSERT_TRUE(s.reachWithGroups("i6", hand.x, hand.y, hand.x - 40, hand.y + 60).ok());
  const double g4 = key("g4"), g5 = key("g5");
  Studio again;
  ASSERT_TRUE(again.openProject(s.saveProject()).ok());
  const std::vector<PointGroup> groups = again.modelGroups("m1").value();
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[1].limits, (GroupLimits{true, -45, 30.5}));
  EXPECT_NEAR(keyOf(again, "g4"), g4, 1e-3);
  EXPECT_NEAR(keyOf(again, "g5"), g5, 1e-3);
}

}  // namespace
}  // namespace ink
