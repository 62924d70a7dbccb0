// Two bones sharing a part: each control point blends the bones' transforms by the binding's
// weights at its place along the first bone, so a point at the elbow weighted half and half
// lands halfway between where each bone alone would carry it.
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

// Upper arm b1 from the origin along +x (100 px), forearm b2 from its tail; the arm part on b1
// shares its points with b2: all b1 at the shoulder, half and half at the elbow and beyond.
DocumentModel elbow() {
  DocumentModel m = makeDocumentModel("m", "arm");
  m.parts = {{"arm", "arm", {"a0"}}};
  Extreme e;
  e.id = "e0";
  e.coords = {0, 0};
  e.curves = {test::segment("a0", {0, 10}, {150, 10})};
  m.extremes = {e};
  m.skeleton.bones = {test::bone("b1", {0, 0, 0}, 100), test::bone("b2", {100, 0, 0}, 100, "b1")};
  BoneBinding b = test::bindPart("arm", "b1");
  b.secondBoneId = "b2";
  b.weights = {{0, 1, 0}, {1, 0.5, 0.5}};
  m.skeleton.bindings = {b};
  return m;
}

TEST(RiggedWeights, a_point_at_the_elbow_lands_halfway_between_the_two_bones_transforms) {
  FrameEvaluator ev;
  ev.setModels({elbow()});
  Scene s;
  Instance inst = test::instanceOf("m");
  const double roll = 90;
  setBonePoses(inst, {{"b2", 0, 0, roll}});
  s.instances = {inst};
  const EvaluatedFrame f = ev.evaluate(s, {}, 0);
  ASSERT_EQ(f.drawing.size(), 1u);
  const Stroke rest = test::segment("a0", {0, 10}, {150, 10});
  const double c = std::cos(glm::radians(roll)), sn = std::sin(glm::radians(roll));
  const Vec2 joint{100, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 q = rest.path.points[k];
    const double t = std::clamp(q.x / 100, 0.0, 1.0);  // its place along the upper arm
    const double w2 = 0.5 * t, w1 = 1 - w2;
    const Vec2 byForearm = joint + Vec2{c * (q.x - joint.x) - sn * (q.y - joint.y), sn * (q.x - joint.x) + c * (q.y - joint.y)};
    const Vec2 expected = q * w1 + byForearm * w2;
    EXPECT_NEAR(f.drawing[0].path.points[k].x, expected.x, 1e-9) << "point " << k;
    EXPECT_NEAR(f.drawing[0].path.points[k].y, expected.y, 1e-9) << "point " << k;
  }
  // The elbow point itself: halfway between staying put and turning a quarter about the joint.
  EXPECT_NEAR(f.drawing[0].path.points[2].x, 95, 1e-9);
  EXPECT_NEAR(f.drawing[0].path.points[2].y, 5, 1e-9);
}

TEST(RiggedWeights, both_bones_at_rest_leave_the_part_as_drawn) {
  FrameEvaluator ev;
  ev.setModels({elbow()});
  Scene s;
  s.instances = {test::instanceOf("m")};
  setBonePoses(s.instances[0], {{"b1", 0, 0, 0}});
  const EvaluatedFrame f = ev.evaluate(s, {}, 0);
  ASSERT_EQ(f.drawing.size(), 1u);
  EXPECT_EQ(f.drawing[0].path.points, test::segment("a0", {0, 10}, {150, 10}).path.points);
}

}  // namespace
}  // namespace ink
