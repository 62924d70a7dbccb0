// Keys on "group:<id>" animate a group's turn on the timeline: the frame between two keys
// shows the drawing posed at the interpolated angle, posed in the model's px before the
// instance's roll and projection.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frame/evaluated_frame.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/doc/document.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/group/group_turns.hpp"
#include "core/model/inbetween.hpp"

namespace ink {
namespace {

// An arm along +x in one extreme: shoulder at 0, elbow at 30, fingertip at 90 (model px), and
// a body curve in no group. The forearm hangs from the upper arm at the elbow.
DocumentModel armModel() {
  DocumentModel m = makeDocumentModel("m", "arm");
  Extreme x;
  x.id = "e0";
  x.coords = {0, 0};
  const float w[4] = {2, 2, 2, 2}, a[4] = {1, 1, 1, 1};
  Stroke arm, body;
  arm.id = "arm", body.id = "body";
  for (int k = 0; k < 3; ++k) {
    const Vec2 p{30.0 * k, 0}, q{30.0 * (k + 1), 0};
    arm.path.append({{p, p + (q - p) / 3.0, p + 2.0 * (q - p) / 3.0, q}}, w, a);
  }
  body.path.append({{Vec2{0, 10}, Vec2{0, 30}, Vec2{0, 50}, Vec2{0, 70}}}, w, a);
  x.curves = {arm, body};
  m.extremes.push_back(x);
  m.groups = {{"g1", "upper arm", {{"arm", 0, 1}}, "", {0, 0}},
              {"g2", "forearm", {{"arm", 1 / 3.0, 1}}, "g1", {30, 0}}};
  return m;
}

Key key(double frame, double value, KeyInterpolation how) {
  Key k;
  k.frame = frame, k.value = value, k.interpolation = how;
  return k;
}

// One instance at the scene's origin, rolled 90 degrees, in front of the resting camera.
struct GroupShot {
  std::vector<DocumentModel> models = {armModel()};
  Scene scene;
  Timeline timeline;
  explicit GroupShot(KeyInterpolation how) {
    Instance in;
    in.id = "i1", in.modelId = "m";
    in.orientation.roll = 90;
    scene.instances.push_back(in);
    timeline.tracks.push_back({{"i1", "group:g1"}, {key(0, 0, how), key(10, 60, how)}});
    timeline.tracks.push_back({{"i1", "group:g2"}, {key(0, 0, how), key(10, -40, how)}});
  }
};

void expectSameDrawing(const std::vector<Stroke>& a, const std::vector<Stroke>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].path.points.size(), b[s].path.points.size());
    for (std::size_t i = 0; i < a[s].path.points.size(); ++i) {
      EXPECT_NEAR(a[s].path.points[i].x, b[s].path.points[i].x, 1e-9) << a[s].id << " " << i;
      EXPECT_NEAR(a[s].path.points[i].y, b[s].path.points[i].y, 1e-9) << a[s].id << " " << i;
    }
    EXPECT_EQ(a[s].path.widths, b[s].path.widths);
  }
}

TEST(GroupKeys, a_frame_between_two_keys_is_posed_at_the_interpolated_angles) {
  for (KeyInterpolation how : {KeyInterpolation::Linear, KeyInterpolation::EaseInOut}) {
    GroupShot shot(how);
    const double frame = 3;
    const EvaluatedFrame f = evaluateFrame(shot.models, shot.scene, shot.timeline, frame);
    ASSERT_EQ(f.instances.size(), 1u);
    // The same keys on any other property give the angles the frame must show.
    const double upper = shot.timeline.tracks[0].valueAt(frame), fore = shot.timeline.tracks[1].valueAt(frame);
    ASSERT_GT(upper, 0);
    ASSERT_LT(upper, 60);
    std::vector<Stroke> expected = inbetween(shot.models[0], f.instances[0].coords);
    turnGroups(expected, shot.models[0].groups, {{"g1", upper}, {"g2", fore}});
    placeDrawing(expected, f.instances[0].placement);
    expectSameDrawing(f.drawing, expected);
  }
}

TEST(GroupKeys, the_arm_is_posed_in_model_px_then_rolled_with_the_instance) {
  GroupShot shot(KeyInterpolation::Linear);
  const EvaluatedFrame f = evaluateFrame(shot.models, shot.scene, shot.timeline, 5);  // g1 30, g2 -20
  ASSERT_EQ(f.instances.size(), 1u);
  const Placement& p = f.instances[0].placement;
  ASSERT_NEAR(p.roll, 90, 1e-9);
  // By hand, in model px: the elbow turns 30 about the shoulder; the forearm 30 - 20 = 10
  // from +x out of the elbow, so the fingertip is 60 px along 10 degrees from it.
  const double d = M_PI / 180;
  const Vec2 elbow = 30.0 * Vec2{std::cos(30 * d), std::sin(30 * d)};
  const Vec2 tip = elbow + 60.0 * Vec2{std::cos(10 * d), std::sin(10 * d)};
  // Then the placement: rolled 90 (x -> -y), scaled, moved to the origin's picture.
  auto placed = [&](Vec2 q) { return p.origin + p.scale * Vec2{-q.y, q.x}; };
  ASSERT_EQ(f.drawing.size(), 2u);
  const std::vector<Vec2>& arm = f.drawing[0].path.points;
  EXPECT_NEAR(arm[3].x, placed(elbow).x, 1e-6);
  EXPECT_NEAR(arm[3].y, placed(elbow).y, 1e-6);
  EXPECT_NEAR(arm[9].x, placed(tip).x, 1e-6);
  EXPECT_NEAR(arm[9].y, placed(tip).y, 1e-6);
  // The body is in no group: only placed.
  EXPECT_NEAR(f.drawing[1].path.points[3].x, placed({0, 70}).x, 1e-6);
  EXPECT_NEAR(f.drawing[1].path.points[3].y, placed({0, 70}).y, 1e-6);
}

TEST(GroupKeys, the_evaluator_kept_between_frames_gives_the_one_shot_frames) {
  GroupShot shot(KeyInterpolation::EaseInOut);
  FrameEvaluator evaluator;
  evaluator.setModels(shot.models);
  for (double frame : {0.0, 7.0, 2.5, 10.0, 4.0}) {
    const EvaluatedFrame& kept = evaluator.evaluate(shot.scene, shot.timeline, frame);
    const EvaluatedFrame once = evaluateFrame(shot.models, shot.scene, shot.timeline, frame);
    EXPECT_EQ(kept.drawing, once.drawing) << frame;
  }
}

TEST(GroupKeys, unturned_groups_leave_the_frame_bit_identical) {
  GroupShot shot(KeyInterpolation::Linear);
  for (Track& t : shot.timeline.tracks)
    for (Key& k : t.keys) k.value = 0;
  GroupShot plain(KeyInterpolation::Linear);
  plain.models[0].groups.clear();
  plain.timeline.tracks.clear();
  EXPECT_EQ(evaluateFrame(shot.models, shot.scene, shot.timeline, 4).drawing,
            evaluateFrame(plain.models, plain.scene, plain.timeline, 4).drawing);
}

TEST(GroupKeys, an_instance_angle_without_keys_poses_every_frame) {
  GroupShot shot(KeyInterpolation::Linear);
  shot.timeline.tracks.clear();
  shot.scene.instances[0].values = {{"group:g1", 30}, {"group:g2", -20}};
  GroupShot keyed(KeyInterpolation::Linear);
  expectSameDrawing(evaluateFrame(shot.models, shot.scene, shot.timeline, 8).drawing,
                    evaluateFrame(keyed.models, keyed.scene, keyed.timeline, 5).drawing);
}

TEST(GroupKeys, a_key_may_only_name_a_group_of_the_instance_model) {
  Document doc;
  doc.models = {armModel()};
  Instance in;
  in.id = "i1", in.modelId = "m";
  doc.scene.instances = {in};
  EditPlan ok = planSetKey(doc, {"i1", "group:g2"}, key(4, 25, KeyInterpolation::Linear));
  EXPECT_TRUE(ok.ok()) << ok.error();
  EditPlan missing = planSetKey(doc, {"i1", "group:g7"}, key(4, 25, KeyInterpolation::Linear));
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("g7"), std::string::npos) << missing.error();
  EXPECT_FALSE(planSetKey(doc, {"camera", "group:g2"}, key(4, 25, KeyInterpolation::Linear)).ok());
  EXPECT_FALSE(planSetKey(doc, {"i1", "group:"}, key(4, 25, KeyInterpolation::Linear)).ok());
}

}  // namespace
}  // namespace ink
