// Bone tracks: "bone:<id>.yaw|.pitch|.roll", level 2's track properties: parsed, held by an
// instance by name as its unkeyed pose, and applied by sceneAtFrame like any other value.
#include <gtest/gtest.h>

#include "core/anim/scene_at_frame.hpp"
#include "core/anim/track_property.hpp"
#include "core/rig/bone_property.hpp"
#include "core/rig/forward_kinematics.hpp"

namespace ink {
namespace {

TEST(BoneProperty, names_round_trip_and_stay_outside_level_one) {
  for (const char* name : {"bone:b1.yaw", "bone:b12.pitch", "bone:b3.roll"}) {
    auto p = parseBoneProperty(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(boneTrackProperty(p->boneId, p->axis), name);
    EXPECT_FALSE(parseTrackProperty(name)) << "level 1 does not read " << name;
    EXPECT_TRUE(namesHigherLevel(name)) << "but holds it for level 2";
  }
  auto p = parseBoneProperty("bone:b7.pitch");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->axis, BoneAxis::Pitch);
  EXPECT_EQ(p->boneId, "b7");
  for (const char* bad : {"bone:", "bone:.yaw", "bone:b1", "bone:b1.twist", "bone:b1.yaw.", "bones:b1.yaw"})
    EXPECT_FALSE(parseBoneProperty(bad)) << bad;
}

TEST(BoneProperty, an_instance_holds_its_pose_by_property_name) {
  Instance inst;
  setBonePoses(inst, {{"b2", 10, 20, 30}});
  EXPECT_EQ(*instanceValue(inst, "bone:b2.pitch"), 20.0);
  EXPECT_EQ(bonePoseOf(inst, "b2"), (BonePose{"b2", 10, 20, 30}));
  EXPECT_EQ(bonePoseOf(inst, "b1"), (BonePose{"b1", 0, 0, 0})) << "a bone no one posed is at rest";

  setInstanceValue(inst, "bone:b2.yaw", -5);
  setInstanceValue(inst, "bone:b1.roll", 45);
  EXPECT_EQ(bonePosesOf(inst), (std::vector<BonePose>{{"b2", -5, 20, 30}, {"b1", 0, 0, 45}}));
  setBonePoses(inst, {{"b3", 1, 2, 3}});
  EXPECT_EQ(bonePosesOf(inst), (std::vector<BonePose>{{"b3", 1, 2, 3}})) << "the whole pose replaced";
}

TEST(BoneProperty, keyable_yaw_pitch_roll_per_bone_in_skeleton_order) {
  Skeleton sk;
  sk.bones = {Bone{"b1", "torso", "", {0, 0, 0}, {1, 0, 0, 0}, 100, {}},
              Bone{"b2", "arm", "b1", {100, 0, 0}, {1, 0, 0, 0}, 50, {}}};
  EXPECT_EQ(boneKeyableProperties(sk), (std::vector<std::string>{"bone:b1.yaw", "bone:b1.pitch", "bone:b1.roll",
                                                                 "bone:b2.yaw", "bone:b2.pitch", "bone:b2.roll"}));
}

TEST(BoneProperty, the_pose_rotations_read_the_instance_values_with_limits) {
  Skeleton sk;
  Bone limited{"b1", "torso", "", {0, 0, 0}, {1, 0, 0, 0}, 100, {}};
  limited.limits.on = true;
  limited.limits.minRoll = -10, limited.limits.maxRoll = 10;
  sk.bones = {limited, Bone{"b2", "arm", "b1", {100, 0, 0}, {1, 0, 0, 0}, 50, {}}};
  Instance inst;
  setBonePoses(inst, {{"b1", 0, 0, 40}, {"b9", 0, 0, 5}});
  const std::vector<glm::dquat> pose = poseRotations(sk, inst);
  ASSERT_EQ(pose.size(), 2u);
  EXPECT_EQ(pose, poseRotations(sk, std::vector<BonePose>{{"b1", 0, 0, 40}})) << "clamped, the unknown bone ignored";
  EXPECT_EQ(pose[1], glm::dquat(1, 0, 0, 0)) << "a bone not named is at rest";
}

// The scratch remembers what each value position named: values reordered, renamed, added or
// taken out between frames, or another skeleton, must read as a fresh scratch reads them.
TEST(BoneProperty, pose_rotations_from_a_kept_scratch_equal_those_from_a_fresh_one) {
  Skeleton sk;
  sk.bones = {Bone{"b1", "torso", "", {0, 0, 0}, {1, 0, 0, 0}, 100, {}},
              Bone{"b2", "arm", "b1", {100, 0, 0}, {1, 0, 0, 0}, 50, {}}};
  Skeleton renamed = sk;
  renamed.bones[0].id = "b2", renamed.bones[1].id = "b1";
  Instance a, b, c;
  setBonePoses(a, {{"b1", 10, 0, 0}, {"b2", 0, 20, 0}});
  setBonePoses(b, {{"b2", 0, 0, 30}, {"b1", 5, 0, 0}});  // the same names, other places
  c = b;
  c.values.insert(c.values.begin(), {"channel:smile", 0.5});
  c.values.pop_back();
  PoseScratch scratch;
  std::vector<glm::dquat> kept;
  for (const Skeleton* s : std::vector<const Skeleton*>{&sk, &renamed, &sk})
    for (const Instance* i : std::vector<const Instance*>{&a, &b, &c, &a}) {
      poseRotationsInto(*s, *i, scratch, kept);
      EXPECT_EQ(kept, poseRotations(*s, *i));
    }
  poseRotationsInto(sk, b, scratch, kept);
  EXPECT_EQ(kept[1], poseRotations(sk, std::vector<BonePose>{{"b2", 0, 0, 30}})[1]);
}

Track keyed(std::string property, double v0, double v1) {
  Track t;
  t.target = {"i1", std::move(property)};
  Key a, b;
  a.frame = 0, a.value = v0;
  b.frame = 10, b.value = v1;
  t.keys = {a, b};
  return t;
}

TEST(BoneProperty, sceneAtFrame_writes_each_tracked_angle_keeping_the_unkeyed_ones) {
  Scene scene;
  Instance inst;
  inst.id = "i1";
  inst.modelId = "m";
  setBonePoses(inst, {{"b1", 1, 2, 3}});
  scene.instances = {inst};
  Timeline timeline;
  timeline.frameCount = 11;
  timeline.tracks = {keyed("bone:b1.yaw", 0, 40), keyed("bone:b2.pitch", 10, 30), keyed("bone:b1.roll", 0, -20),
                     keyed("bone:b2.roll", 5, 5)};
  const Scene at = sceneAtFrame(scene, timeline, 5);
  ASSERT_EQ(at.instances.size(), 1u);
  EXPECT_EQ(bonePosesOf(at.instances[0]), (std::vector<BonePose>{{"b1", 20, 2, -10}, {"b2", 0, 20, 5}}));
  EXPECT_EQ(scene.instances[0], inst) << "the scene itself is untouched";
}

}  // namespace
}  // namespace ink
