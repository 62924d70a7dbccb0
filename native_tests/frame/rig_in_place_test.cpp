// Where a posed part's drawing goes: each extreme's drawing is placed relative to where it has
// the bone's rest head. An extreme drawn for the part is drawn in place (turned about its own
// bone's head, which stays where the front drawing has it); a whole-model extreme is the front
// turned about the model's origin. Either way the bone's head in the drawing lands on the bone's
// projected head, at the extremes and in between.
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

const glm::dvec3 kArmHead{60, 50, 0};

// The arm drawn in place at `yaw`: its front curves (starting at the bone's head, pointing
// right) turned about the head, foreshortened by cos(yaw) (mirrored about the head at 180).
std::vector<Stroke> armInPlace(double yaw) {
  const double k = std::cos(glm::radians(yaw));
  const double x = kArmHead.x;
  return {test::segment("a0", {x, 45}, {x + 90 * k, 40}), test::segment("a1", {x, 55}, {x + 95 * k, 60})};
}

// The character with its arm bone's head at kArmHead (where its front drawing has the arm
// start) and the arm drawn in place at `yaws`.
DocumentModel armDrawnInPlace(std::vector<double> yaws) {
  DocumentModel m = test::character();
  m.skeleton.bones[1].head = kArmHead;
  m.extremes[0].curves[2] = armInPlace(0)[0], m.extremes[0].curves[3] = armInPlace(0)[1];
  for (double yaw : yaws) {
    Extreme e;
    e.id = "arm" + std::to_string(int(yaw));
    e.coords = {0, 0};
    e.curves = test::characterCurves(0);
    const std::vector<Stroke> arm = armInPlace(yaw);
    e.curves[2] = arm[0], e.curves[3] = arm[1];
    e.partCoords = {{"arm", {yaw, 0}}};
    m.extremes.push_back(e);
  }
  return m;
}

// The instance moved so that the arm's head sits on the camera's optical axis (scene (0, 0)):
// seen without parallax, the bone's view yaw is its pose yaw.
Scene armOnAxis(double yaw) {
  Scene s;
  Instance inst = test::instanceOf("m", -kArmHead);
  setBonePoses(inst, {{"b2", yaw, 0, 0}});
  s.instances = {inst};
  return s;
}

void expectPlaced(const Stroke& drawn, const Stroke& drawing, Vec2 shift, const std::string& what) {
  ASSERT_EQ(drawn.path.points.size(), drawing.path.points.size()) << what;
  for (std::size_t k = 0; k < drawing.path.points.size(); ++k) {
    EXPECT_NEAR(drawn.path.points[k].x, drawing.path.points[k].x + shift.x, 1e-9) << what << " point " << k;
    EXPECT_NEAR(drawn.path.points[k].y, drawing.path.points[k].y + shift.y, 1e-9) << what << " point " << k;
  }
}

TEST(RiggedInPlace, a_part_drawn_in_place_at_yaw_180_lands_on_its_bone_head_not_mirrored_about_the_origin) {
  FrameEvaluator ev;
  ev.setModels({armDrawnInPlace({0, 180})});
  const EvaluatedFrame f = ev.evaluate(armOnAxis(180), {}, 0);
  // The bone turned about its head leaves the head on the axis: the mirrored drawing is moved
  // from its head (60, 50) to (0, 0). Turned about the model's origin it would sit 120 px left.
  const std::vector<Stroke> mirrored = armInPlace(180);
  for (std::size_t c = 0; c < 2; ++c) {
    const Stroke* s = test::strokeOf(f, mirrored[c].id);
    ASSERT_NE(s, nullptr);
    expectPlaced(*s, mirrored[c], {-kArmHead.x, -kArmHead.y}, mirrored[c].id);
  }
  EXPECT_NEAR(test::strokeOf(f, "a0")->path.points[0].x, 0, 1e-9) << "the arm starts at its bone's head";
  EXPECT_LT(test::strokeOf(f, "a0")->path.points[3].x, -80) << "and reaches out to the left, mirrored about it";
}

TEST(RiggedInPlace, in_between_extremes_drawn_in_place_the_head_stays_on_the_bone_and_the_blend_is_continuous) {
  FrameEvaluator ev;
  ev.setModels({armDrawnInPlace({0, 90, 180, 270})});
  std::vector<Vec2> last;
  double largestStep = 0;
  for (double yaw = 0; yaw <= 360; yaw += 1) {
    Scene s = armOnAxis(yaw);
    setBonePose(s.instances[0], {"b1", 0, 0, 10});  // posed, also where the arm's bone is at rest
    const EvaluatedFrame f = ev.evaluate(s, {}, 0);
    std::vector<Vec2> points;
    for (const char* id : {"a0", "a1"}) {
      const Stroke* s = test::strokeOf(f, id);
      ASSERT_NE(s, nullptr) << id << " at yaw " << yaw;
      // Every extreme starts the curve at the head's height on the head: so does every blend.
      EXPECT_NEAR(s->path.points[0].x, 0, 1e-9) << id << " at yaw " << yaw;
      points.insert(points.end(), s->path.points.begin(), s->path.points.end());
    }
    for (std::size_t k = 0; k < last.size(); ++k) largestStep = std::max(largestStep, glm::distance(points[k], last[k]));
    last = points;
  }
  // Tips 90-95 px from the head, blended linearly over 90 degrees: ~1 px a degree, no jump.
  EXPECT_LT(largestStep, 1.2);
  EXPECT_GT(largestStep, 0.5) << "the arm does turn";
}

TEST(RiggedInPlace, a_whole_model_extreme_is_placed_by_the_rest_head_turned_with_it_about_the_origin) {
  DocumentModel m = test::character();
  m.skeleton.bones[1].head = kArmHead;
  FrameEvaluator ev;
  ev.setModels({m});
  const EvaluatedFrame f = ev.evaluate(armOnAxis(90), {}, 0);
  // The whole model seen from its right has the arm's head (60, 50, 0) at (0, 50): the side
  // drawing is moved from there to the bone's projected head.
  const std::vector<Stroke> side = test::characterCurves(90);
  for (std::size_t c : {2u, 3u}) {
    const Stroke* s = test::strokeOf(f, side[c].id);
    ASSERT_NE(s, nullptr);
    expectPlaced(*s, side[c], {0, -50}, side[c].id);
  }
}

TEST(RiggedInPlace, a_part_drawn_in_place_whose_bone_is_at_rest_follows_the_turned_instance) {
  // Another bone posed, the arm's at rest, the instance turned half round: the arm's back view
  // (drawn in place) sits at the arm's head as the turned model shows it, not where the front has it.
  FrameEvaluator ev;
  ev.setModels({armDrawnInPlace({0, 180})});
  Scene s = armOnAxis(0);
  s.instances[0].orientation = {180, 0, 0};
  s.instances[0].position = {kArmHead.x, -kArmHead.y, 0};  // the turned head (-60, 50) on the axis
  setBonePoses(s.instances[0], {{"b1", 0, 0, 10}});
  const EvaluatedFrame f = ev.evaluate(s, {}, 0);
  const std::vector<Stroke> mirrored = armInPlace(180);
  for (std::size_t c = 0; c < 2; ++c) {
    const Stroke* a = test::strokeOf(f, mirrored[c].id);
    ASSERT_NE(a, nullptr);
    expectPlaced(*a, mirrored[c], {-kArmHead.x, -kArmHead.y}, mirrored[c].id);
  }
}

}  // namespace
}  // namespace ink
