#include "core/anim/scene_at_frame.hpp"
#include "core/anim/track_property.hpp"

#include <gtest/gtest.h>

namespace ink {

namespace {

Track linearTrack(std::string object, std::string property, double v0, double v1) {
  Track t;
  t.target = {std::move(object), std::move(property)};
  Key a, b;
  a.frame = 0, a.value = v0;
  b.frame = 10, b.value = v1;
  t.keys = {a, b};
  return t;
}

Scene twoInstances() {
  Scene s;
  Instance a;
  a.id = "a";
  a.modelId = "m";
  a.position = {1, 2, 3};
  a.orientation = {10, 20, 30};
  a.values = {{"channel:smile", 0.25}};
  Instance b = a;
  b.id = "b";
  s.instances = {a, b};
  return s;
}

Model smiley() {
  Model m = makeModel("m", "face");
  m.channels.push_back({"smile", "smile", ChannelKind::Custom, 0, 1, 0.5});
  m.channels.push_back({"blink", "blink", ChannelKind::Custom, 0, 1, 0.1});
  return m;
}

}  // namespace

TEST(SceneAtFrame, tracks_set_instance_and_camera_properties_and_leave_the_rest) {
  Scene scene = twoInstances();
  Timeline tl;
  tl.tracks = {linearTrack("a", "position.x", 0, 100), linearTrack("a", "yaw", 0, 90),
               linearTrack("camera", "zoom", 1, 3), linearTrack("camera", "position.z", -1000, -500),
               linearTrack("camera", "roll", 0, 20)};
  Scene s = sceneAtFrame(scene, tl, 5);
  EXPECT_DOUBLE_EQ(s.instances[0].position.x, 50);
  EXPECT_DOUBLE_EQ(s.instances[0].position.y, 2);  // untracked
  EXPECT_DOUBLE_EQ(s.instances[0].orientation.yaw, 45);
  EXPECT_DOUBLE_EQ(s.instances[0].orientation.pitch, 20);
  EXPECT_EQ(s.instances[1], scene.instances[1]);
  EXPECT_DOUBLE_EQ(s.camera.zoom, 2);
  EXPECT_DOUBLE_EQ(s.camera.position.z, -750);
  EXPECT_DOUBLE_EQ(s.camera.orientation.roll, 10);
  EXPECT_DOUBLE_EQ(s.camera.position.x, 0);
}

TEST(SceneAtFrame, tracks_without_keys_or_for_unknown_targets_change_nothing) {
  Scene scene = twoInstances();
  Timeline tl;
  Track empty;
  empty.target = {"a", "position.x"};
  tl.tracks = {empty, linearTrack("nobody", "position.x", 5, 5), linearTrack("a", "colour", 1, 1),
               linearTrack("camera", "channel:smile", 1, 1), linearTrack("a", "channel:", 1, 1)};
  EXPECT_EQ(sceneAtFrame(scene, tl, 3), scene);
}

TEST(SceneAtFrame, a_channel_track_replaces_or_adds_the_instance_value) {
  Timeline tl;
  tl.tracks = {linearTrack("a", "channel:smile", 0, 1), linearTrack("b", "channel:blink", 1, 0)};
  Scene s = sceneAtFrame(twoInstances(), tl, 2.5);
  ASSERT_EQ(s.instances[0].values.size(), 1u);
  EXPECT_DOUBLE_EQ(s.instances[0].values[0].second, 0.25);
  ASSERT_EQ(s.instances[1].values.size(), 2u);
  EXPECT_EQ(s.instances[1].values[1].first, "channel:blink");
  EXPECT_DOUBLE_EQ(s.instances[1].values[1].second, 0.75);
}

TEST(SceneAtFrame, apply_track_value_reports_missing_targets) {
  Scene s = twoInstances();
  EXPECT_TRUE(applyTrackValue(s, {"b", "pitch"}, 7));
  EXPECT_EQ(s.instances[1].orientation.pitch, 7);
  EXPECT_FALSE(applyTrackValue(s, {"c", "pitch"}, 7));
  EXPECT_FALSE(applyTrackValue(s, {"camera", "channel:x"}, 7));
}

TEST(InstanceCoords, view_angles_then_instance_values_then_channel_defaults) {
  Instance i = twoInstances().instances[0];
  ViewAngles view{123, -20, 5};
  std::vector<double> c = instanceCoords(smiley().channels, i, view);
  EXPECT_EQ(c, (std::vector<double>{123, -20, 0.25, 0.1}));
}

TEST(InstanceCoords, custom_values_are_clamped_to_the_channel_range) {
  Instance i = twoInstances().instances[0];
  i.values = {{"channel:smile", 7}, {"channel:blink", -3}};
  std::vector<double> c = instanceCoords(smiley().channels, i, ViewAngles{});
  EXPECT_EQ(c[2], 1);
  EXPECT_EQ(c[3], 0);
}

}  // namespace ink

namespace ink {

// The looked-from position is only a guess: in any order, and with names the instance lacks,
// the values end as a search from the start leaves them.
TEST(SetInstanceValue, from_a_remembered_position_it_sets_what_a_search_from_the_start_sets) {
  Instance base;
  for (int k = 0; k < 6; ++k) base.values.emplace_back("bone:b" + std::to_string(k) + ".yaw", 0.0);
  const std::vector<std::string> order = {"bone:b3.yaw", "bone:b4.yaw", "bone:b0.yaw", "bone:new.yaw",
                                          "bone:b5.yaw", "bone:b0.yaw", "bone:new.yaw", "bone:b2.yaw"};
  Instance plain = base, hinted = base;
  std::size_t from = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    setInstanceValue(plain, order[k], double(k + 1));
    setInstanceValue(hinted, order[k], double(k + 1), from);
    ASSERT_EQ(hinted.values, plain.values) << "after " << order[k];
  }
  EXPECT_EQ(plain.values.size(), 7u);  // "bone:new.yaw" added once
}

TEST(SceneAtFrame, into_a_scene_used_before_gives_the_same_scene_as_a_fresh_one) {
  const Scene two = twoInstances();
  Scene one = two;
  one.instances.pop_back();
  one.instances[0].values.emplace_back("bone:b1.roll", 4);
  Timeline tl;
  tl.tracks = {linearTrack("a", "channel:smile", 0, 1), linearTrack("b", "position.x", 5, 15),
               linearTrack("a", "bone:b1.roll", 0, 90)};
  Scene reused;
  for (const Scene* s : std::vector<const Scene*>{&two, &one, &two}) {
    for (double f : {0.0, 3.5, 10.0}) {
      sceneAtFrameInto(*s, tl, f, reused);
      const Scene fresh = sceneAtFrame(*s, tl, f);
      ASSERT_EQ(reused.instances.size(), fresh.instances.size());
      for (std::size_t i = 0; i < fresh.instances.size(); ++i) {
        EXPECT_EQ(reused.instances[i].id, fresh.instances[i].id);
        EXPECT_EQ(reused.instances[i].values, fresh.instances[i].values);
        EXPECT_EQ(reused.instances[i].position.x, fresh.instances[i].position.x);
      }
    }
  }
  sceneAtFrameInto(two, tl, 5, reused);
  EXPECT_DOUBLE_EQ(reused.instances[1].position.x, 10);
  EXPECT_DOUBLE_EQ(*instanceValue(reused.instances[0], "channel:smile"), 0.5);
}

}  // namespace ink
