// Bone tracks: "bone:<id>.yaw|.pitch|.roll" in the one property grammar, read and written on an
// instance's unkeyed pose, listed for keying after the groups, and applied by sceneAtFrame.
#include <gtest/gtest.h>

#include "core/anim/scene_at_frame.hpp"
#include "core/anim/track_property.hpp"
#include "native_tests/anim/rig_fixtures.hpp"

namespace ink {
namespace {

TEST(BoneTrackProperty, names_round_trip_through_the_grammar) {
  for (const char* name : {"bone:b1.yaw", "bone:b12.pitch", "bone:b3.roll"}) {
    auto p = parseTrackProperty(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(trackPropertyName(*p), name);
    EXPECT_TRUE(instanceHas(*p));
    EXPECT_FALSE(cameraHas(*p));
  }
  auto p = parseTrackProperty("bone:b7.pitch");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, PropertyKind::BonePitch);
  EXPECT_EQ(p->bone, "b7");
  EXPECT_TRUE(p->channel.empty() && p->group.empty());
  for (const char* bad : {"bone:", "bone:.yaw", "bone:b1", "bone:b1.twist", "bone:b1.yaw.", "bones:b1.yaw"})
    EXPECT_FALSE(parseTrackProperty(bad)) << bad;
}

TEST(BoneTrackProperty, reads_and_writes_the_instances_pose) {
  const Model m = test::character();
  Instance inst = test::instanceOf("m");
  inst.bonePoses = {{"b2", 10, 20, 30}};
  EXPECT_EQ(readProperty(inst, *parseTrackProperty("bone:b2.pitch"), &m), 20.0);
  EXPECT_EQ(readProperty(inst, *parseTrackProperty("bone:b2.roll")), 30.0);
  EXPECT_EQ(readProperty(inst, *parseTrackProperty("bone:b1.yaw"), &m), 0.0) << "a bone no one posed is at rest";
  EXPECT_FALSE(readProperty(inst, *parseTrackProperty("bone:b1.yaw")));
  EXPECT_FALSE(readProperty(inst, *parseTrackProperty("bone:b9.yaw"), &m));
  Camera camera;
  EXPECT_FALSE(readProperty(camera, *parseTrackProperty("bone:b1.yaw")));
  EXPECT_FALSE(writeProperty(camera, *parseTrackProperty("bone:b1.yaw"), 4));

  EXPECT_TRUE(writeProperty(inst, *parseTrackProperty("bone:b2.yaw"), -5));
  EXPECT_TRUE(writeProperty(inst, *parseTrackProperty("bone:b1.roll"), 45));
  EXPECT_EQ(inst.bonePoses, (std::vector<BonePose>{{"b2", -5, 20, 30}, {"b1", 0, 0, 45}}));
}

TEST(BoneTrackProperty, keyable_after_the_groups_yaw_pitch_roll_per_bone) {
  Model m = test::character();
  m.groups = {PointGroup{"g1", "hand", {}, "", {0, 0}}};
  const std::vector<std::string> names = instanceKeyableProperties(m);
  const std::vector<std::string> tail(names.end() - 7, names.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"group:g1", "bone:b1.yaw", "bone:b1.pitch", "bone:b1.roll", "bone:b2.yaw",
                                            "bone:b2.pitch", "bone:b2.roll"}));
  for (const std::string& n : names) EXPECT_TRUE(readProperty(Instance{}, *parseTrackProperty(n), &m)) << n;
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

TEST(BoneTrackProperty, sceneAtFrame_writes_each_tracked_bone_once_keeping_its_unkeyed_angles) {
  Scene scene;
  Instance inst = test::instanceOf("m");
  inst.bonePoses = {{"b1", 1, 2, 3}};
  scene.instances = {inst};
  Timeline timeline;
  timeline.frameCount = 11;
  timeline.tracks = {keyed("bone:b1.yaw", 0, 40), keyed("bone:b2.pitch", 10, 30), keyed("bone:b1.roll", 0, -20),
                     keyed("bone:b2.roll", 5, 5)};
  const Scene at = sceneAtFrame(scene, timeline, 5);
  ASSERT_EQ(at.instances.size(), 1u);
  EXPECT_EQ(at.instances[0].bonePoses, (std::vector<BonePose>{{"b1", 20, 2, -10}, {"b2", 0, 20, 5}}));
  EXPECT_EQ(scene.instances[0].bonePoses, inst.bonePoses) << "the scene itself is untouched";
}

TEST(BoneTrackProperty, bone_tracks_pose_the_drawing) {
  // A keyed roll turns the torso at that frame as the same unkeyed pose would.
  FrameEvaluator keyedEv, poseEv;
  keyedEv.setModels({test::character()});
  poseEv.setModels({test::character()});
  Scene scene;
  scene.instances = {test::instanceOf("m")};
  Timeline timeline;
  timeline.tracks = {keyed("bone:b1.roll", 0, 60)};
  Scene posed = scene;
  posed.instances[0].bonePoses = {{"b1", 0, 0, 30}};
  EXPECT_EQ(keyedEv.evaluate(scene, timeline, 5).drawing, poseEv.evaluate(posed, {}, 0).drawing);
}

}  // namespace
}  // namespace ink
