// Every level's properties of a document's instance together: level 1's placement and
// channels, level 3's "group:<id>", level 2's "bone:<id>.<axis>": parsed, listed for keying in
// that order, and read with the rest values of what the model has.
#include <gtest/gtest.h>

#include "core/doc/keyable.hpp"

namespace ink {
namespace {

DocumentModel armModel() {
  DocumentModel m = makeDocumentModel("m", "arm");
  m.channels.push_back({"smile", "smile", ChannelKind::Custom, 0, 1, 0.5});
  m.groups = {{"g1", "upper arm", {{"arm", 0, 1}}, "", {0, 0}},
              {"g2", "forearm", {{"arm", 0.5, 1}}, "g1", {30, 0}}};
  m.skeleton.bones = {Bone{"b1", "torso", "", {0, 0, 0}, {1, 0, 0, 0}, 100, {}}};
  return m;
}

TEST(Keyable, names_of_every_level_parse_and_others_do_not) {
  auto group = parseKeyable("group:g12");
  ASSERT_TRUE(group);
  EXPECT_EQ(group->level, Keyable::Level::Group);
  EXPECT_EQ(group->id, "g12");
  auto bone = parseKeyable("bone:b7.roll");
  ASSERT_TRUE(bone);
  EXPECT_EQ(bone->level, Keyable::Level::Bone);
  EXPECT_EQ(bone->id, "b7");
  EXPECT_EQ(bone->axis, BoneAxis::Roll);
  auto channel = parseKeyable("channel:smile");
  ASSERT_TRUE(channel);
  EXPECT_EQ(channel->level, Keyable::Level::Scene);
  EXPECT_EQ(channel->scene.kind, PropertyKind::Channel);
  for (const char* bad : {"group:", "group", "groups:g1", "bone:b1", "bone:b1.twist", "channel:", "size"})
    EXPECT_FALSE(parseKeyable(bad)) << bad;
}

TEST(Keyable, keyable_channels_then_groups_then_bones_in_the_model_order) {
  const std::vector<std::string> names = instanceKeyableProperties(armModel());
  const std::vector<std::string> tail(names.end() - 6, names.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"channel:smile", "group:g1", "group:g2", "bone:b1.yaw", "bone:b1.pitch",
                                            "bone:b1.roll"}));
  DocumentModel plain = armModel();
  plain.groups.clear();
  EXPECT_EQ(instanceKeyableProperties(plain).size(), names.size() - 2);
  for (const std::string& n : names) EXPECT_TRUE(readInstanceProperty(Instance{}, n, &plain) || n.starts_with("group:")) << n;
}

TEST(Keyable, a_group_or_bone_never_turned_is_at_rest_for_a_model_that_has_it) {
  const DocumentModel model = armModel();
  Instance in;
  in.values = {{"channel:smile", 0.25}, {"group:g2", -17.5}};
  EXPECT_EQ(readInstanceProperty(in, "group:g2", &model), -17.5);
  EXPECT_EQ(readInstanceProperty(in, "group:g1", &model), 0.0);
  EXPECT_FALSE(readInstanceProperty(in, "group:g1").has_value()) << "no model, no rest value";
  EXPECT_FALSE(readInstanceProperty(in, "group:g9", &model).has_value());
  EXPECT_EQ(readInstanceProperty(in, "bone:b1.pitch", &model), 0.0);
  EXPECT_FALSE(readInstanceProperty(in, "bone:b9.pitch", &model).has_value());
  EXPECT_EQ(readInstanceProperty(in, "channel:smile", &model), 0.25);
}

}  // namespace
}  // namespace ink
