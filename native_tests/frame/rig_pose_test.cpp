// Posing a bone moves its part: a roll in the picture plane turns the part's curves about the
// bone's head by exactly that angle; a bone turned away from the camera draws its part from the
// extremes drawn for that view.
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

using test::character;

// The torso's head placed on the camera's optical axis, so the roll is seen without parallax.
Scene onAxis(std::vector<BonePose> pose) {
  Scene s;
  Instance inst = test::instanceOf("m", {0, 0, 0});
  setBonePoses(inst, std::move(pose));
  s.instances = {inst};
  return s;
}

TEST(RiggedPose, a_roll_turns_the_part_about_its_bone_head_by_that_angle) {
  DocumentModel m = character();
  m.skeleton.bones[0].head = {0, 0, 0};
  FrameEvaluator ev;
  ev.setModels({m});
  const EvaluatedFrame rest = ev.evaluate(onAxis({}), {}, 0);
  for (double roll : {30.0, -75.0, 160.0}) {
    const EvaluatedFrame posed = ev.evaluate(onAxis({{"b1", 0, 0, roll}}), {}, 0);
    const double c = std::cos(glm::radians(roll)), s = std::sin(glm::radians(roll));
    for (const char* id : {"t0", "t1"}) {
      const Stroke* before = test::strokeOf(rest, id);
      const Stroke* after = test::strokeOf(posed, id);
      ASSERT_TRUE(before && after) << id;
      ASSERT_EQ(before->path.points.size(), after->path.points.size());
      for (std::size_t k = 0; k < before->path.points.size(); ++k) {
        const Vec2 q = before->path.points[k];  // the head sits at the picture's centre
        const Vec2 expected{c * q.x - s * q.y, s * q.x + c * q.y};
        EXPECT_NEAR(after->path.points[k].x, expected.x, 1e-9) << id << " point " << k << " roll " << roll;
        EXPECT_NEAR(after->path.points[k].y, expected.y, 1e-9) << id << " point " << k << " roll " << roll;
      }
    }
    EXPECT_EQ(*test::strokeOf(posed, "a0"), *test::strokeOf(rest, "a0")) << "the arm's bone did not move";
  }
}

// The arm has extremes of its own at yaw 0 and 90 (partCoords): straight, and bent.
DocumentModel armWithOwnExtremes() {
  DocumentModel m = character();
  m.skeleton.bones[1].head = {0, 0, 0};
  for (double yaw : {0.0, 90.0}) {
    Extreme e;
    e.id = yaw == 0 ? "arm0" : "arm90";
    e.coords = {0, 0};
    e.curves = test::characterCurves(0);
    const double bend = yaw == 0 ? 0 : 30;
    e.curves[2] = test::segment("a0", {0, -5}, {80, -5 + bend});
    e.curves[3] = test::segment("a1", {0, 5}, {70 - bend, 5 + bend});
    e.partCoords = {{"arm", {yaw, 0}}};
    m.extremes.push_back(e);
  }
  return m;
}

TEST(RiggedPose, a_bone_yawed_90_draws_its_part_from_the_90_degree_extreme_and_blends_at_45) {
  const DocumentModel m = armWithOwnExtremes();
  FrameEvaluator ev;
  ev.setModels({m});
  const Stroke a0at0 = test::segment("a0", {0, -5}, {80, -5});
  const Stroke a0at90 = test::segment("a0", {0, -5}, {80, 25});
  for (double yaw : {90.0, 45.0}) {
    const EvaluatedFrame f = ev.evaluate(onAxis({{"b2", yaw, 0, 0}}), {}, 0);
    const Stroke* a0 = test::strokeOf(f, "a0");
    ASSERT_NE(a0, nullptr);
    const double k = yaw / 90;  // the weight of the 90-degree extreme
    for (std::size_t p = 0; p < 4; ++p) {
      const Vec2 expected = a0at0.path.points[p] * (1 - k) + a0at90.path.points[p] * k;
      EXPECT_NEAR(a0->path.points[p].x, expected.x, 1e-9) << "yaw " << yaw << " point " << p;
      EXPECT_NEAR(a0->path.points[p].y, expected.y, 1e-9) << "yaw " << yaw << " point " << p;
    }
  }
}

TEST(RiggedPose, the_part_extremes_stay_out_of_the_whole_model_drawing_and_draw_their_part_also_at_rest) {
  // At rest the other parts are drawn from the whole-model extremes only, as in level 1; the arm
  // from its own extremes (at rest as posed, so leaving rest never swaps its drawing).
  FrameEvaluator ev;
  ev.setModels({armWithOwnExtremes()});
  const EvaluatedFrame f = ev.evaluate(onAxis({}), {}, 0);
  DocumentModel whole = character();
  whole.skeleton = {};
  FrameEvaluator level1;
  level1.setModels({whole});
  const EvaluatedFrame l1 = level1.evaluate(onAxis({}), {}, 0);
  ASSERT_EQ(f.drawing.size(), l1.drawing.size());
  for (const char* id : {"t0", "t1", "u0"}) {
    ASSERT_TRUE(test::strokeOf(f, id) && test::strokeOf(l1, id)) << id;
    EXPECT_EQ(*test::strokeOf(f, id), *test::strokeOf(l1, id)) << id;
  }
  const Stroke straight = test::segment("a0", {0, -5}, {80, -5});  // the arm's own front extreme
  const Stroke* a0 = test::strokeOf(f, "a0");
  ASSERT_NE(a0, nullptr);
  for (std::size_t p = 0; p < 4; ++p) EXPECT_NEAR(glm::distance(a0->path.points[p], straight.path.points[p]), 0, 1e-9) << p;
  // Level-1 in-betweening of the same model without bones leaves them out.
  DocumentModel unrigged = armWithOwnExtremes();
  unrigged.skeleton = {};
  FrameEvaluator plain;
  plain.setModels({unrigged});
  EXPECT_EQ(plain.evaluate(onAxis({}), {}, 0).drawing, l1.drawing);
}

TEST(RiggedPose, partViews_give_each_part_its_bone_coords_and_depth) {
  DocumentModel m = armWithOwnExtremes();
  RiggedModel rig;
  rig.build(m, m.skeleton);
  ASSERT_TRUE(rig.rigged());
  EXPECT_EQ(rig.viewIds(), (std::vector<std::string>{"torso", "arm", ""}));
  Instance inst = test::instanceOf("m");
  setBonePoses(inst, {{"b2", 60, 0, 0}});
  std::vector<PartView> views;
  rig.partViews(inst, Camera{}, views);
  ASSERT_EQ(views.size(), 3u);
  EXPECT_EQ(views[1].boneId, "b2");
  EXPECT_NEAR(views[1].coords[0], 60, 1e-9);
  EXPECT_NEAR(views[0].coords[0], 0, 1e-12);
  // The arm's midpoint turned 60 degrees towards the camera: 50 sin 60 nearer than 1000.
  EXPECT_NEAR(views[1].depth, 1000 - 50 * std::sin(glm::radians(60.0)), 1e-9);
  EXPECT_NEAR(views[2].depth, 1000, 1e-12);
  const std::vector<ScreenBone> bones = rig.screenBones(inst, Camera{});
  ASSERT_EQ(bones.size(), 2u);
  EXPECT_NEAR(bones[0].tail.x, 100, 1e-9);
  EXPECT_TRUE(bones[0].inFront);
}

}  // namespace
}  // namespace ink
