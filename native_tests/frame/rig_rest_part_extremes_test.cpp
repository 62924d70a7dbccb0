// A part with extremes of its own is drawn from them at rest too: the frame at rest and the
// frame with some bone posed by a hair show the same drawing (no pop as a pose leaves rest).
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

// The character with its arm drawn for itself at yaw 0 and 90, unlike the whole-model extremes
// at those views (a thicker, shorter arm), so drawing it from the wrong extremes shows.
DocumentModel armWithItsOwnExtremes() {
  DocumentModel m = test::character();
  for (double yaw : {0.0, 90.0}) {
    Extreme e;
    e.id = "arm" + std::to_string(int(yaw));
    e.coords = {0, 0};
    e.curves = test::characterCurves(0);
    const double k = std::cos(glm::radians(yaw));
    e.curves[2] = test::segment("a0", {0, 40}, {30 + 20 * k, 30});
    e.curves[3] = test::segment("a1", {0, 60}, {30 + 20 * k, 70});
    e.partCoords = {{"arm", {yaw, 0}}};
    m.extremes.push_back(e);
  }
  return m;
}

Scene turnedInstance(std::vector<BonePose> pose) {
  Scene s;
  Instance inst = test::instanceOf("m");
  inst.orientation.yaw = 90;
  setBonePoses(inst, std::move(pose));
  s.instances = {inst};
  return s;
}

TEST(RiggedRestPartExtremes, a_bone_rolled_by_a_billionth_of_a_degree_leaves_the_drawing_where_it_was_at_rest) {
  FrameEvaluator ev;
  ev.setModels({armWithItsOwnExtremes()});
  const EvaluatedFrame rest = ev.evaluate(turnedInstance({}), {}, 0);
  const EvaluatedFrame hair = ev.evaluate(turnedInstance({{"b1", 0, 0, 1e-9}}), {}, 0);
  ASSERT_EQ(rest.drawing.size(), hair.drawing.size());
  for (const Stroke& s : rest.drawing) {
    const Stroke* h = test::strokeOf(hair, s.id);
    ASSERT_NE(h, nullptr) << s.id;
    ASSERT_EQ(h->path.points.size(), s.path.points.size()) << s.id;
    for (std::size_t k = 0; k < s.path.points.size(); ++k)
      EXPECT_NEAR(glm::distance(h->path.points[k], s.path.points[k]), 0, 1e-6) << s.id << " point " << k;
  }
  // The arm at rest is its own extreme's drawing (about 30 px from end to end), not the whole
  // model's at yaw 90 (5 px).
  const Stroke* arm = test::strokeOf(rest, "a0");
  ASSERT_NE(arm, nullptr);
  EXPECT_GT(glm::distance(arm->path.points.front(), arm->path.points.back()), 20);
}

}  // namespace
}  // namespace ink
