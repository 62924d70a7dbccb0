// A bone's tracks pose the drawing at a frame exactly as the same unkeyed pose would.
#include <gtest/gtest.h>

#include "core/rig/bone_property.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

TEST(BoneTracks, a_keyed_turn_poses_the_drawing_as_the_same_unkeyed_pose) {
  FrameEvaluator keyedEv, poseEv;
  keyedEv.setModels({test::character()});
  poseEv.setModels({test::character()});
  Scene scene;
  scene.instances = {test::instanceOf("m")};
  Timeline timeline;
  Track roll;
  roll.target = {"i1", "bone:b1.roll"};
  Key a, b;
  a.frame = 0, a.value = 0;
  b.frame = 10, b.value = 60;
  roll.keys = {a, b};
  timeline.tracks = {roll};
  Scene posed = scene;
  setBonePoses(posed.instances[0], {{"b1", 0, 0, 30}});
  EXPECT_EQ(keyedEv.evaluate(scene, timeline, 5).drawing, poseEv.evaluate(posed, {}, 0).drawing);
}

}  // namespace
}  // namespace ink
