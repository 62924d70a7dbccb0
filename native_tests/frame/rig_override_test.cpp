// The animator's overrides win over the automatic drawing order: "arm in front of torso" over a
// range of frames or of view angles, and "as drawn in extreme e" while e is the nearest extreme;
// a later override wins over an earlier one.
#include <gtest/gtest.h>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

using test::drawnInFront;

// The arm (head at z -20) yawed -90: its midpoint 30 px deeper than the torso's, so the
// automatic order draws it behind. A second whole extreme at yaw 180 draws the arm first.
DocumentModel armBehind(std::vector<OrderOverride> overrides) {
  DocumentModel m = test::character(-20);
  Extreme back;
  back.id = "e180";
  back.coords = {180, 0};
  back.curves = test::characterCurves(180);
  std::rotate(back.curves.begin(), back.curves.begin() + 2, back.curves.begin() + 4);  // arm, torso, unbound
  m.extremes.push_back(back);
  m.skeleton.overrides = std::move(overrides);
  return m;
}

OrderOverride inFront(std::string front, std::string back, std::string channel, double from, double to) {
  OrderOverride o;
  o.id = "o" + front;
  o.kind = OrderOverrideKind::InFront;
  o.frontPart = std::move(front);
  o.backPart = std::move(back);
  o.rangeChannel = std::move(channel);
  o.from = from, o.to = to;
  return o;
}

OrderOverride asDrawnIn(std::string extreme) {
  OrderOverride o;
  o.id = "o" + extreme;
  o.kind = OrderOverrideKind::ExtremeOrder;
  o.extremeId = std::move(extreme);
  return o;
}

std::vector<std::string> orderAt(const DocumentModel& m, double frame, double instanceYaw = 0) {
  FrameEvaluator ev;
  ev.setModels({m});
  Scene s;
  Instance inst = test::instanceOf("m");
  inst.orientation.yaw = instanceYaw;
  setBonePoses(inst, {{"b2", -90, 0, 0}});
  s.instances = {inst};
  const EvaluatedFrame f = ev.evaluate(s, {}, frame);
  return f.instances.at(0).partOrder;
}

TEST(RiggedOverrides, without_overrides_the_arm_is_behind) {
  EXPECT_TRUE(drawnInFront(orderAt(armBehind({}), 15), "torso", "arm"));
  EXPECT_TRUE(drawnInFront(orderAt(armBehind({}), 15, 5), "torso", "arm"));
}

TEST(RiggedOverrides, in_front_over_a_frame_range) {
  const DocumentModel m = armBehind({inFront("arm", "torso", "", 10, 20)});
  EXPECT_TRUE(drawnInFront(orderAt(m, 9), "torso", "arm"));
  EXPECT_TRUE(drawnInFront(orderAt(m, 10), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(m, 20), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(m, 21), "torso", "arm"));
}

TEST(RiggedOverrides, in_front_over_a_yaw_range_that_wraps_through_360) {
  const DocumentModel m = armBehind({inFront("arm", "torso", "yaw", 350, 10)});
  EXPECT_TRUE(drawnInFront(orderAt(m, 0, 5), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(m, 0, -5), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(m, 0, 20), "torso", "arm"));
}

TEST(RiggedOverrides, the_nearest_extremes_order_while_it_is_nearest) {
  // Seen at yaw 5 the nearest extreme is e0 (torso, then arm): its order wins over depth.
  const DocumentModel e0 = armBehind({asDrawnIn("e0")});
  EXPECT_TRUE(drawnInFront(orderAt(e0, 0, 5), "arm", "torso"));
  // Seen at yaw 175 the arm's midpoint is nearer than the torso's: depth draws it in front,
  // an override of e0 does not apply, one of e180 (arm first) puts it behind.
  EXPECT_TRUE(drawnInFront(orderAt(armBehind({}), 0, 175), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(e0, 0, 175), "arm", "torso"));
  EXPECT_TRUE(drawnInFront(orderAt(armBehind({asDrawnIn("e180")}), 0, 175), "torso", "arm"));
}

TEST(RiggedOverrides, a_later_override_wins) {
  const DocumentModel m = armBehind({asDrawnIn("e0"), inFront("torso", "arm", "", 0, 100)});
  EXPECT_TRUE(drawnInFront(orderAt(m, 5, 5), "torso", "arm"));
  const DocumentModel n = armBehind({inFront("torso", "arm", "", 0, 100), asDrawnIn("e0")});
  EXPECT_TRUE(drawnInFront(orderAt(n, 5, 5), "arm", "torso"));
}

TEST(RiggedOverrides, the_drawing_follows_the_order) {
  // The strokes come part by part in the order partOrder reports (here the automatic one:
  // the arm deepest, then the torso and the unbound curves at the instance's depth).
  FrameEvaluator ev;
  ev.setModels({armBehind({})});
  Scene s;
  Instance inst = test::instanceOf("m");
  setBonePoses(inst, {{"b2", -90, 0, 0}});
  s.instances = {inst};
  const EvaluatedFrame f = ev.evaluate(s, {}, 0);
  std::vector<std::string> ids;
  for (const Stroke& st : f.drawing) ids.push_back(st.id);
  ASSERT_EQ(f.instances[0].partOrder, (std::vector<std::string>{"arm", "torso", ""}));
  EXPECT_EQ(ids, (std::vector<std::string>{"a0", "a1", "t0", "t1", "u0"}));
}

}  // namespace
}  // namespace ink
