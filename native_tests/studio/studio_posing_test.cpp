// Posing a rigged instance at the current frame through the studio (the hand example).
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

Studio& handStudio(Studio& s) {
  (void)s.resize(800, 600, 1);
  EXPECT_TRUE(s.openProject(test::exampleText("hand")).ok());
  return s;
}

}  // namespace

TEST(StudioPosing, the_pose_tool_poses_the_timelines_instance_when_it_has_bones) {
  Studio s;
  handStudio(s);
  EXPECT_EQ(s.poseInstance(), "i1");
  const std::string second = s.addInstance(s.document().models.at(0).id).value();
  EXPECT_EQ(s.timelineInstance(), second);
  EXPECT_EQ(s.poseInstance(), second) << "the timeline's instance, not the first rigged one";
  ASSERT_TRUE(s.setPoseInstance("i1").ok());
  EXPECT_EQ(s.poseInstance(), "i1") << "chosen for the Pose tool";
  ASSERT_TRUE(s.setTimelineInstance(second).ok());
  EXPECT_EQ(s.poseInstance(), second) << "choosing the timeline's instance again follows it";
  EXPECT_FALSE(s.setPoseInstance("i9").ok());
}

TEST(StudioPosing, a_bone_posed_at_a_frame_is_keyed_there_and_undone_in_one_step) {
  Studio s;
  handStudio(s);
  s.goToFrame(20);
  const std::size_t tracks = s.document().timeline.tracks.size();
  ASSERT_TRUE(s.poseBone("i1", "b3", 0, 0, 35).ok());
  EXPECT_NEAR(s.bonePose("i1", "b3").value().roll, 35, 1e-6);
  EXPECT_GT(s.document().timeline.tracks.size(), tracks);
  EXPECT_FALSE(s.bonePose("i1", "b99").ok());
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.document().timeline.tracks.size(), tracks);
}

TEST(StudioPosing, copy_and_paste_a_pose_between_frames) {
  Studio s;
  handStudio(s);
  s.goToFrame(10);
  ASSERT_TRUE(s.poseBone("i1", "b1", 20, 0, 0).ok());
  std::vector<BonePose> pose = s.copyPose("i1");
  ASSERT_EQ(pose.size(), 7u);
  s.goToFrame(30);
  ASSERT_TRUE(s.pastePose("i1", pose).ok());
  EXPECT_NEAR(s.bonePose("i1", "b1").value().yaw, 20, 1e-6);
  pose[0].yaw = NAN;
  EXPECT_FALSE(s.pastePose("i1", pose).ok());
}

TEST(StudioPosing, the_camera_view_gives_the_parts_order_and_the_bones_on_screen) {
  Studio s;
  handStudio(s);
  s.frame();
  Result<std::vector<std::string>> order = s.partOrder("i1");
  ASSERT_TRUE(order.ok());
  EXPECT_EQ(order.value().size(), 7u);
  Result<std::vector<ScreenBone>> bones = s.screenBones("i1");
  ASSERT_TRUE(bones.ok());
  EXPECT_EQ(bones.value().size(), 7u);
  EXPECT_FALSE(s.partOrder("i9").ok());
  EXPECT_FALSE(s.screenBones("i9").ok());
}

TEST(StudioPosing, the_drawing_shown_is_that_of_the_current_frame_even_before_the_next_frame_is_drawn) {
  Studio s;
  handStudio(s);
  s.frame();
  s.goToFrame(30);
  ASSERT_TRUE(s.partOrder("i1").ok());  // evaluates frame 30, with no frame() yet
  Studio fresh;
  handStudio(fresh);
  fresh.goToFrame(30);
  fresh.frame();
  ASSERT_EQ(s.shownStrokeCount(), fresh.shownStrokeCount());
  for (std::size_t i = 0; i < fresh.shownStrokeCount(); ++i)
    EXPECT_EQ(s.shownStroke(i)->path.points, fresh.shownStroke(i)->path.points) << "stroke " << i;
  // An edit changes the document the sketch-layer view points into: the view follows at once.
  Studio sketch;
  (void)sketch.resize(800, 600, 1);
  ASSERT_TRUE(test::drawLine(sketch, {10, 10}, {200, 10}).ok());
  sketch.frame();
  ASSERT_TRUE(test::drawLine(sketch, {10, 50}, {200, 50}).ok());  // the strokes' vector may move
  ASSERT_TRUE(sketch.undo().ok());
  ASSERT_EQ(sketch.shownStrokeCount(), 1u);
  EXPECT_EQ(sketch.shownStroke(0), &sketch.document().strokes[0]);
}

TEST(StudioPosing, ik_reaches_and_the_chain_length_is_a_whole_number_of_bones) {
  Studio s;
  handStudio(s);
  ASSERT_TRUE(s.setIkChainLength(2).ok());
  EXPECT_EQ(s.ikChainLength(), 2u);
  EXPECT_FALSE(s.setIkChainLength(1.5).ok());
  EXPECT_EQ(s.ikChainLength(), 2u);
  Result<std::vector<ScreenBone>> bones = s.screenBones("i1");
  ASSERT_TRUE(bones.ok());
  const Vec2 tip = bones.value()[2].tail;
  ASSERT_TRUE(s.reachFor("i1", "b3", 2, tip.x + 20, tip.y - 20).ok());
  EXPECT_FALSE(s.reachFor("i1", "b3", 0, 0, 0).ok());
  EXPECT_FALSE(s.reachFor("i1", "b3", 2, NAN, 0).ok());
}

TEST(StudioPosing, the_skeleton_is_read_as_the_panel_shows_it) {
  Studio s;
  handStudio(s);
  const std::string model = s.document().models.at(0).id;
  Result<SkeletonInfo> sk = s.skeleton(model);
  ASSERT_TRUE(sk.ok());
  EXPECT_EQ(sk.value().bones.size(), 7u);
  EXPECT_EQ(sk.value().bones[0].name, "forearm");
  EXPECT_FALSE(sk.value().bindings.empty());
  EXPECT_FALSE(s.skeleton("m404").ok());
}

}  // namespace ink
