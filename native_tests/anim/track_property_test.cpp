#include "core/anim/track_property.hpp"

#include <set>

#include <gtest/gtest.h>

namespace ink {

namespace {

Model trackedSmiley() {
  Model m = makeModel("m", "face");
  m.channels.push_back({"smile", "smile", ChannelKind::Custom, 0, 1, 0.5});
  m.channels.push_back({"blink", "blink", ChannelKind::Custom, 0, 1, 0.1});
  return m;
}

Instance placed() {
  Instance in;
  in.id = "a";
  in.modelId = "m";
  in.position = {1, 2, 3};
  in.orientation = {10, 20, 30};
  in.values = {{"channel:smile", 0.25}};
  return in;
}

TrackProperty parsed(const std::string& name) {
  auto p = parseTrackProperty(name);
  EXPECT_TRUE(p.has_value()) << name;
  return p.value_or(TrackProperty{});
}

}  // namespace

TEST(TrackProperty, every_keyable_name_parses_and_prints_back_the_same) {
  std::vector<std::string> names = cameraKeyableProperties();
  for (const std::string& n : instanceKeyableProperties(trackedSmiley())) names.push_back(n);
  for (const std::string& n : names) EXPECT_EQ(trackPropertyName(parsed(n)), n);
}

TEST(TrackProperty, names_outside_the_grammar_are_refused) {
  for (const char* bad : {"", "scale", "position", "position.w", "Yaw", " yaw", "yaw ", "channel:",
                          "channel", "channels:smile", "zoom.x", "group:g1", "bone:b1.yaw"})
    EXPECT_FALSE(parseTrackProperty(bad).has_value()) << '"' << bad << '"';
}

TEST(TrackProperty, a_channel_name_carries_its_id) {
  TrackProperty p = parsed("channel:mouth:open");
  EXPECT_EQ(p.kind, PropertyKind::Channel);
  EXPECT_EQ(p.channel, "mouth:open");
}

TEST(TrackProperty, every_instance_property_reads_back_what_was_written_and_nothing_else_changes) {
  const Model m = trackedSmiley();
  double value = 100;
  for (const std::string& name : instanceKeyableProperties(m)) {
    const TrackProperty p = parsed(name);
    Instance in = placed();
    const Instance before = in;
    ASSERT_TRUE(writeProperty(in, p, value)) << name;
    EXPECT_EQ(readProperty(in, p, &m), value) << name;
    for (const std::string& other : instanceKeyableProperties(m)) {
      if (other == name) continue;
      EXPECT_EQ(readProperty(in, parsed(other), &m), readProperty(before, parsed(other), &m)) << name << " moved " << other;
    }
    value += 7;
  }
}

TEST(TrackProperty, every_camera_property_reads_back_what_was_written_and_nothing_else_changes) {
  double value = 3;
  for (const std::string& name : cameraKeyableProperties()) {
    const TrackProperty p = parsed(name);
    Camera c;
    const Camera before = c;
    ASSERT_TRUE(writeProperty(c, p, value)) << name;
    EXPECT_EQ(readProperty(c, p), value) << name;
    for (const std::string& other : cameraKeyableProperties())
      if (other != name) EXPECT_EQ(readProperty(c, parsed(other)), readProperty(before, parsed(other))) << name << " moved " << other;
    value += 11;
  }
}

TEST(TrackProperty, the_camera_has_no_channels_and_an_instance_no_zoom) {
  Camera c;
  const Camera camera = c;
  EXPECT_FALSE(writeProperty(c, parsed("channel:smile"), 1));
  EXPECT_FALSE(readProperty(c, parsed("channel:smile")).has_value());
  EXPECT_EQ(c, camera);
  Instance in = placed();
  EXPECT_FALSE(writeProperty(in, parsed("zoom"), 2));
  EXPECT_FALSE(readProperty(in, parsed("zoom")).has_value());
  EXPECT_EQ(in, placed());
  EXPECT_FALSE(cameraHas(parsed("channel:smile")));
  EXPECT_FALSE(instanceHas(parsed("zoom")));
  EXPECT_TRUE(cameraHas(parsed("roll")) && instanceHas(parsed("roll")));
}

TEST(TrackProperty, an_unset_channel_reads_as_the_models_default_and_writing_adds_it) {
  const Model m = trackedSmiley();
  Instance in = placed();
  EXPECT_EQ(readProperty(in, parsed("channel:blink"), &m), 0.1);
  EXPECT_FALSE(readProperty(in, parsed("channel:blink")).has_value()) << "no model, no default";
  EXPECT_FALSE(readProperty(in, parsed("channel:frown"), &m).has_value());
  ASSERT_TRUE(writeProperty(in, parsed("channel:blink"), 0.9));
  EXPECT_EQ(in.values.size(), 2u);
  EXPECT_EQ(readProperty(in, parsed("channel:blink")), 0.9);
}

TEST(TrackProperty, an_instance_keys_its_placement_and_custom_channels_but_not_the_view_channels) {
  const std::vector<std::string> names = instanceKeyableProperties(trackedSmiley());
  const std::set<std::string> set(names.begin(), names.end());
  EXPECT_EQ(set.size(), names.size()) << "no name twice";
  EXPECT_TRUE(set.count("channel:smile") && set.count("channel:blink") && set.count("position.z"));
  EXPECT_FALSE(set.count("channel:yaw") || set.count("channel:pitch") || set.count("zoom"));
  const std::vector<std::string> camera = cameraKeyableProperties();
  EXPECT_EQ(std::set<std::string>(camera.begin(), camera.end()).count("zoom"), 1u);
}

}  // namespace ink
