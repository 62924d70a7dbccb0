// A rigged model with its skeleton at rest is its level-1 self: the same strokes, bit for bit,
// as the model without bones, however the instance and camera are placed; and a part whose
// bone chain is at rest keeps its level-1 curves while another part is posed.
#include <gtest/gtest.h>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

using test::character;

Scene sceneWith(Instance instance) {
  Scene s;
  s.instances = {std::move(instance)};
  s.camera.position = {40, -30, -900};
  s.camera.orientation = {5, -3, 2};
  s.camera.zoom = 1.2;
  return s;
}

TEST(RiggedRest, rest_pose_draws_exactly_the_unbound_model) {
  DocumentModel rigged = character();
  DocumentModel unbound = rigged;
  unbound.skeleton = {};
  for (Orientation o : {Orientation{0, 0, 0}, Orientation{30, 10, 15}, Orientation{75, -20, -40}}) {
    Instance inst = test::instanceOf("m", {120, -40, 300});
    inst.orientation = o;
    setBonePoses(inst, {{"b1", 0, 0, 0}});  // a listed bone at zero is at rest too
    FrameEvaluator withBones, without;
    withBones.setModels({rigged});
    without.setModels({unbound});
    const EvaluatedFrame a = withBones.evaluate(sceneWith(inst), {}, 0);
    const EvaluatedFrame b = without.evaluate(sceneWith(inst), {}, 0);
    ASSERT_EQ(a.drawing.size(), 5u);
    EXPECT_EQ(a.drawing, b.drawing) << "orientation yaw " << o.yaw;
    ASSERT_EQ(a.instances.size(), 1u);
    EXPECT_EQ(a.instances[0].partOrder, (std::vector<std::string>{"torso", "arm", ""}));
    EXPECT_TRUE(b.instances[0].partOrder.empty());
  }
}

TEST(RiggedRest, a_part_whose_chain_is_at_rest_keeps_its_level1_curves) {
  DocumentModel rigged = character();
  DocumentModel unbound = rigged;
  unbound.skeleton = {};
  Instance inst = test::instanceOf("m", {50, 20, 100});
  inst.orientation = {20, 5, 10};
  FrameEvaluator without;
  without.setModels({unbound});
  const EvaluatedFrame level1 = without.evaluate(sceneWith(inst), {}, 0);
  setBonePoses(inst, {{"b2", 25, -10, 30}});
  FrameEvaluator withBones;
  withBones.setModels({rigged});
  const EvaluatedFrame posed = withBones.evaluate(sceneWith(inst), {}, 0);
  for (const char* id : {"t0", "t1", "u0"}) {
    ASSERT_NE(test::strokeOf(posed, id), nullptr) << id;
    EXPECT_EQ(*test::strokeOf(posed, id), *test::strokeOf(level1, id)) << id;
  }
  for (const char* id : {"a0", "a1"}) {
    ASSERT_NE(test::strokeOf(posed, id), nullptr) << id;
    EXPECT_NE(test::strokeOf(posed, id)->path.points, test::strokeOf(level1, id)->path.points) << id;
  }
}

}  // namespace
}  // namespace ink
