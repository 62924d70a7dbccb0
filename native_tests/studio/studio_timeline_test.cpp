// The scene and the timeline through the studio: instances, properties, keys, the playhead.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioTimeline, an_instance_of_the_selected_model_becomes_the_timelines) {
  Studio s;
  Studio empty;
  EXPECT_EQ(empty.addInstance("").error(), "make a model first (Models → New)");
  test::TwoExtremes t = test::makeTwoExtremes(s);
  Result<std::string> a = s.addInstance("");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(s.document().scene.instances.at(0).modelId, t.model);
  EXPECT_EQ(s.timelineInstance(), a.value());
  const std::string b = s.addInstance(t.model).value();
  EXPECT_EQ(s.timelineInstance(), b);
  ASSERT_TRUE(s.setTimelineInstance(a.value()).ok());
  EXPECT_EQ(s.timelineInstance(), a.value());
  EXPECT_FALSE(s.setTimelineInstance("i999").ok());
  ASSERT_TRUE(s.deleteInstance(a.value()).ok());
  EXPECT_EQ(s.timelineInstance(), b) << "the chosen one gone: the first";
}

TEST(StudioTimeline, a_value_is_the_scenes_until_keyed_then_the_tracks) {
  Studio s;
  test::makeTwoExtremes(s);
  const std::string inst = s.addInstance("").value();
  ASSERT_TRUE(s.setValue(inst, "position.x", 50, false).ok());
  EXPECT_EQ(s.propertyValue(inst, "position.x").value(), 50);
  EXPECT_TRUE(s.document().timeline.tracks.empty()) << "not animated: the scene's value";
  ASSERT_TRUE(s.setValue(inst, "position.x", 80, true).ok());
  s.goToFrame(10);
  ASSERT_TRUE(s.setValue(inst, "position.x", 180, false).ok()) << "animated now: a key";
  s.goToFrame(5);
  EXPECT_NEAR(s.propertyValue(inst, "position.x").value(), 130, 1e-9);
  EXPECT_EQ(s.propertyValue(inst, "wobble").error(), "unknown property wobble");
  EXPECT_EQ(s.propertyValue("i99", "yaw").error(), "no instance i99");
  EXPECT_FALSE(s.propertyValue("camera", "channel:c1").ok());
}

TEST(StudioTimeline, keys_move_and_go_and_the_playhead_jumps_between_them) {
  Studio s;
  ASSERT_TRUE(s.setKey("camera", "zoom", 4, 2, "ease", 0, 0, 0).ok());
  ASSERT_TRUE(s.setKey("camera", "zoom", 12, 3, "tcb", 0.5, 0, 0).ok());
  EXPECT_EQ(s.timeline().tracks.at(0).keys.at(1).interpolation, "tcb");
  EXPECT_EQ(s.goToKey(+1), 4);
  EXPECT_EQ(s.goToKey(+1), 12);
  EXPECT_EQ(s.goToKey(+1), 12) << "no key after the last";
  EXPECT_EQ(s.goToKey(-1), 4);
  EXPECT_FALSE(s.moveKey("camera", "zoom", 4, 12).ok()) << "onto another key";
  ASSERT_TRUE(s.moveKey("camera", "zoom", 4, 6).ok());
  ASSERT_TRUE(s.deleteKey("camera", "zoom", 6).ok());
  EXPECT_EQ(s.timeline().tracks.at(0).keys.size(), 1u);
}

TEST(StudioTimeline, frame_rate_and_length_are_whole_numbers_the_file_holds) {
  Studio s;
  EXPECT_FALSE(s.setFps(24.5).ok());
  EXPECT_FALSE(s.setFps(13).ok());
  ASSERT_TRUE(s.setFps(12).ok());
  s.goToFrame(40);
  EXPECT_FALSE(s.setFrameCount(0).ok());
  EXPECT_FALSE(s.setFrameCount(NAN).ok());
  ASSERT_TRUE(s.setFrameCount(20).ok());
  EXPECT_EQ(s.currentFrame(), 19) << "the playhead stays on the shorter timeline";
}

TEST(StudioTimeline, playback_follows_the_clock_at_the_project_rate) {
  Studio s;
  ASSERT_TRUE(s.setFps(24).ok());
  s.play(0);
  EXPECT_TRUE(s.playing());
  EXPECT_TRUE(s.cameraView());
  s.tick(500);
  EXPECT_EQ(s.currentFrame(), 12);
  s.setLoop(false);
  s.pause();
  s.play(1000);
  s.tick(100000);
  EXPECT_EQ(s.currentFrame(), 47);
  EXPECT_FALSE(s.playing());
}

TEST(StudioTimeline, a_group_angle_is_keyed_and_shown_in_the_camera_view) {
  Studio s;
  test::makeTwoExtremes(s);
  // A group of the model: every point of the extreme edited, boxed with the Group tool.
  ASSERT_TRUE(s.setTool("group").ok());
  ASSERT_TRUE(s.setPickShape("box").ok());
  ASSERT_TRUE(test::drag(s, {20, 20}, {500, 400}).ok());
  ASSERT_GT(s.pickedPointCount(), 0u);
  const std::string group = s.saveGroup("all", false).value();
  const std::string inst = s.addInstance("").value();
  EXPECT_FALSE(s.setGroupAngle(inst, "g99", 30).ok()) << "the model has no such group";
  EXPECT_FALSE(s.setGroupAngle(inst, group, NAN).ok());
  EXPECT_FALSE(s.cameraView());
  s.goToFrame(6);
  ASSERT_TRUE(s.setGroupAngle(inst, group, 30).ok());
  EXPECT_TRUE(s.cameraView()) << "the hierarchy is posed in the camera's picture";
  EXPECT_EQ(s.propertyValue(inst, "group:" + group).value(), 30);
  const TimelineInfo t = s.timeline();
  ASSERT_EQ(t.tracks.size(), 1u);
  EXPECT_EQ(t.tracks[0].keys.at(0).frame, 6);
  EXPECT_EQ(s.hierarchyInstance(s.selectedModel()), inst);
  EXPECT_EQ(s.hierarchyInstance("m999"), "");
}

}  // namespace ink
