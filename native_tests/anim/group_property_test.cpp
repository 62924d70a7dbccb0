// "group:<id>": a group of the model's hierarchy, turned per instance, is a property like a
// channel: parsed, read, written and listed among what can be keyed.
#include <gtest/gtest.h>

#include "core/anim/track_property.hpp"

namespace ink {
namespace {

Model armModel() {
  Model m = makeModel("m", "arm");
  m.channels.push_back({"smile", "smile", ChannelKind::Custom, 0, 1, 0.5});
  m.groups = {{"g1", "upper arm", {{"arm", 0, 1}}, "", {0, 0}},
              {"g2", "forearm", {{"arm", 0.5, 1}}, "g1", {30, 0}}};
  return m;
}

TEST(GroupProperty, a_group_name_carries_its_id_and_prints_back) {
  auto p = parseTrackProperty("group:g12");
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, PropertyKind::GroupAngle);
  EXPECT_EQ(p->group, "g12");
  EXPECT_TRUE(p->channel.empty());
  EXPECT_EQ(trackPropertyName(*p), "group:g12");
  EXPECT_FALSE(parseTrackProperty("group:").has_value());
  EXPECT_FALSE(parseTrackProperty("group").has_value());
  EXPECT_FALSE(parseTrackProperty("groups:g1").has_value());
}

TEST(GroupProperty, belongs_to_instances_not_the_camera) {
  const TrackProperty p = *parseTrackProperty("group:g1");
  EXPECT_TRUE(instanceHas(p));
  EXPECT_FALSE(cameraHas(p));
  Camera camera;
  const Camera before = camera;
  EXPECT_FALSE(writeProperty(camera, p, 30));
  EXPECT_EQ(camera, before);
  EXPECT_FALSE(readProperty(camera, p).has_value());
}

TEST(GroupProperty, writes_and_reads_the_instance_group_angle_touching_nothing_else) {
  const Model model = armModel();
  Instance in;
  in.id = "a";
  in.modelId = "m";
  in.channelValues = {{"smile", 0.25}};
  const TrackProperty forearm = *parseTrackProperty("group:g2");
  // Never turned: at rest for a group of the model, no value for one it lacks.
  EXPECT_EQ(readProperty(in, forearm, &model), 0.0);
  EXPECT_FALSE(readProperty(in, forearm).has_value());
  EXPECT_FALSE(readProperty(in, *parseTrackProperty("group:g9"), &model).has_value());

  Instance turned = in;
  ASSERT_TRUE(writeProperty(turned, forearm, 42));
  ASSERT_TRUE(writeProperty(turned, forearm, -17.5));  // replaces, does not add
  EXPECT_EQ(turned.groupAngles, (std::vector<std::pair<std::string, double>>{{"g2", -17.5}}));
  EXPECT_EQ(readProperty(turned, forearm, &model), -17.5);
  turned.groupAngles.clear();
  EXPECT_EQ(turned, in);
}

TEST(GroupProperty, keyable_after_the_custom_channels_in_the_model_order) {
  const std::vector<std::string> names = instanceKeyableProperties(armModel());
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[names.size() - 3], "channel:smile");
  EXPECT_EQ(names[names.size() - 2], "group:g1");
  EXPECT_EQ(names[names.size() - 1], "group:g2");
  Model plain = armModel();
  plain.groups.clear();
  EXPECT_EQ(instanceKeyableProperties(plain).size(), names.size() - 2);
}

}  // namespace
}  // namespace ink
