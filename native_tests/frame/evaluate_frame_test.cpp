#include "core/frame/evaluated_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/trigonometric.hpp>

#include "core/frame/frame_evaluator.hpp"
#include "core/anim/rotation.hpp"
#include "core/model/inbetween.hpp"

namespace ink {

namespace {

// A curve whose control points move affinely with the view (yaw Y, pitch P), so that any
// bilinear blend of the four corner extremes is again the same formula at the blended (Y, P).
Stroke curveAt(const std::string& id, double Y, double P, double lift) {
  Stroke s;
  s.id = id;
  s.path.points = {{-40 - Y, lift}, {-10, lift - 40 - P}, {10 + Y / 2, lift - 40}, {40 + Y, lift + P / 3}};
  s.path.widths = {2, 3, 3, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

Extreme houseExtreme(double Y, double P) {
  Extreme e;
  e.id = "e" + std::to_string(int(Y)) + "_" + std::to_string(int(P));
  e.coords = {Y, P};
  e.curves = {curveAt("wall", Y, P, 0), curveAt("roof", Y, P, -60)};
  return e;
}

DocumentModel house() {
  DocumentModel m = makeDocumentModel("house", "House");
  for (double Y : {0.0, 30.0})
    for (double P : {0.0, 45.0}) m.extremes.push_back(houseExtreme(Y, P));
  return m;
}

Key linearKey(double frame, double value) {
  Key k;
  k.frame = frame;
  k.value = value;
  return k;
}

Track track(std::string object, std::string property, double v0, double v1, double lastFrame) {
  Track t;
  t.target = {std::move(object), std::move(property)};
  t.keys = {linearKey(0, v0), linearKey(lastFrame, v1)};
  return t;
}

Scene oneHouse(glm::dvec3 at = {0, 0, 0}) {
  Scene s;
  Instance i;
  i.id = "i1";
  i.modelId = "house";
  i.position = at;
  s.instances.push_back(i);
  s.camera.position = at + glm::dvec3{0, 0, -1000};
  return s;
}

// The camera orbits the house from the front (0, 0) to (yaw -30, pitch -45), looking at it:
// the view sweeps the house's extremes from (0°, 0°) to (30°, 45°).
Timeline cameraSweep(int lastFrame) {
  const glm::dvec3 end = rotationOf({-30, -45, 0}) * glm::dvec3{0, 0, -1000};
  Timeline t;
  t.frameCount = lastFrame + 1;
  t.tracks = {track("camera", "yaw", 0, -30, lastFrame), track("camera", "pitch", 0, -45, lastFrame),
              track("camera", "position.x", 0, end.x, lastFrame),
              track("camera", "position.y", 0, end.y, lastFrame),
              track("camera", "position.z", -1000, end.z, lastFrame)};
  return t;
}

void expectSameDrawing(const std::vector<Stroke>& got, const std::vector<Stroke>& want, Vec2 offset,
                       double scale = 1) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].id, want[i].id);
    ASSERT_EQ(got[i].path.points.size(), want[i].path.points.size());
    for (std::size_t k = 0; k < got[i].path.points.size(); ++k) {
      EXPECT_NEAR(got[i].path.points[k].x, offset.x + scale * want[i].path.points[k].x, 1e-9);
      EXPECT_NEAR(got[i].path.points[k].y, offset.y + scale * want[i].path.points[k].y, 1e-9);
      EXPECT_NEAR(got[i].path.widths[k], scale * want[i].path.widths[k], 1e-5);
    }
  }
}

}  // namespace

TEST(FrameEval, the_camera_sweep_starts_on_the_front_extreme) {
  const DocumentModel m = house();
  EvaluatedFrame f = evaluateFrame({m}, oneHouse(), cameraSweep(24), 0);
  ASSERT_EQ(f.instances.size(), 1u);
  EXPECT_NEAR(f.instances[0].coords[0], 0, 1e-9);
  EXPECT_NEAR(f.instances[0].coords[1], 0, 1e-9);
  expectSameDrawing(f.drawing, m.extremes[0].curves, {0, 0});
}

TEST(FrameEval, the_camera_sweep_ends_on_the_last_key_and_its_extreme) {
  const DocumentModel m = house();
  for (double frame : {24.0, 30.0}) {
    EvaluatedFrame f = evaluateFrame({m}, oneHouse(), cameraSweep(24), frame);
    ASSERT_EQ(f.instances.size(), 1u);
    EXPECT_NEAR(f.instances[0].coords[0], 30, 1e-9) << frame;
    EXPECT_NEAR(f.instances[0].coords[1], 45, 1e-9) << frame;
    EXPECT_NEAR(f.instances[0].placement.scale, 1, 1e-12);  // still 1000 px away, looking at it
    expectSameDrawing(f.drawing, m.extremes[3].curves, {0, 0});
  }
}

TEST(FrameEval, in_between_frames_follow_the_camera_through_channel_space) {
  const DocumentModel m = house();
  FrameEvaluator ev;
  ev.setModels({m});
  double yaw = 0, pitch = 0;
  for (int frame = 1; frame < 24; ++frame) {
    const EvaluatedFrame& f = ev.evaluate(oneHouse(), cameraSweep(24), frame);
    ASSERT_EQ(f.instances.size(), 1u);
    const EvaluatedInstance& pose = f.instances[0];
    EXPECT_GT(pose.coords[0], yaw) << frame;
    EXPECT_LT(pose.coords[0], 30) << frame;
    EXPECT_GT(pose.coords[1], pitch) << frame;
    EXPECT_LT(pose.coords[1], 45) << frame;
    yaw = pose.coords[0];
    pitch = pose.coords[1];
    // The drawing is the in-between at those coords, placed where the house projects.
    std::vector<Stroke> expected = inbetween(m, pose.coords);
    placeDrawing(expected, pose.placement);
    expectSameDrawing(f.drawing, expected, {0, 0});
    // The house's shape formula at the pose's coords (the blend is exactly bilinear).
    Stroke wall = curveAt("wall", pose.coords[0], pose.coords[1], 0);
    std::vector<Stroke> formula = {wall};
    placeDrawing(formula, pose.placement);
    EXPECT_NEAR(f.drawing[0].path.points[0].x, formula[0].path.points[0].x, 1e-9);
    EXPECT_NEAR(f.drawing[0].path.points[3].y, formula[0].path.points[3].y, 1e-9);
  }
}

TEST(FrameEval, an_instance_is_placed_at_its_projected_position_and_scale) {
  const DocumentModel m = house();
  Scene s = oneHouse();
  s.instances[0].position = {0, 0, 1000};  // twice as far as the rest depth
  s.camera.zoom = 1.5;
  EvaluatedFrame f = evaluateFrame({m}, s, Timeline{}, 0);
  ASSERT_EQ(f.instances.size(), 1u);
  EXPECT_DOUBLE_EQ(f.instances[0].depth, 2000);
  expectSameDrawing(f.drawing, m.extremes[0].curves, {0, 0}, 0.75);
}

TEST(FrameEval, an_instance_off_the_axis_is_seen_in_perspective_and_moves_with_a_pan) {
  const DocumentModel m = house();
  Scene s = oneHouse();
  s.instances[0].position = {200, 0, 0};
  EvaluatedFrame f = evaluateFrame({m}, s, Timeline{}, 0);
  ASSERT_EQ(f.instances.size(), 1u);
  // The camera sees it from its left of the axis: a little of the side at -x, yaw just below 360.
  EXPECT_NEAR(f.instances[0].coords[0], 360 - glm::degrees(std::atan(0.2)), 1e-9);
  EXPECT_NEAR(f.instances[0].placement.origin.x, 200, 1e-9);
  EXPECT_NEAR(f.instances[0].placement.origin.y, 0, 1e-9);
}

TEST(FrameEval, a_rolled_instance_turns_its_drawing) {
  const DocumentModel m = house();
  Scene s = oneHouse();
  s.instances[0].orientation.roll = 90;
  EvaluatedFrame f = evaluateFrame({m}, s, Timeline{}, 0);
  ASSERT_FALSE(f.drawing.empty());
  const Vec2 q = m.extremes[0].curves[0].path.points[3];
  EXPECT_NEAR(f.drawing[0].path.points[3].x, -q.y, 1e-9);
  EXPECT_NEAR(f.drawing[0].path.points[3].y, q.x, 1e-9);
}

TEST(FrameEval, instances_are_drawn_back_to_front_by_depth) {
  const DocumentModel m = house();
  Scene s = oneHouse();
  Instance near = s.instances[0], far = s.instances[0], missing = s.instances[0];
  near.id = "near";
  far.id = "far";
  far.position.z = 500;
  missing.id = "ghost";
  missing.modelId = "no such model";
  s.instances = {near, missing, far};
  Timeline t;
  t.tracks = {track("near", "position.z", 0, 900, 10)};  // passes behind "far" after frame 5.55
  EvaluatedFrame f0 = evaluateFrame({m}, s, t, 0);
  ASSERT_EQ(f0.instances.size(), 2u);
  EXPECT_EQ(f0.instances[0].instanceId, "far");
  EXPECT_EQ(f0.instances[1].instanceId, "near");
  EXPECT_EQ(f0.instances[1].firstStroke, 2u);
  EXPECT_EQ(f0.drawing.size(), 4u);
  EvaluatedFrame f9 = evaluateFrame({m}, s, t, 9);
  ASSERT_EQ(f9.instances.size(), 2u);
  EXPECT_EQ(f9.instances[0].instanceId, "near");
  EXPECT_GT(f9.instances[0].depth, f9.instances[1].depth);
}

TEST(FrameEval, instances_behind_the_camera_are_left_out) {
  const DocumentModel m = house();
  Scene s = oneHouse();
  s.instances[0].position.z = -1200;
  EvaluatedFrame f = evaluateFrame({m}, s, Timeline{}, 0);
  EXPECT_TRUE(f.instances.empty());
  EXPECT_TRUE(f.drawing.empty());
}

TEST(FrameEval, custom_channels_come_from_tracks_then_instance_values_then_defaults) {
  DocumentModel m = house();
  m.channels.push_back({"smoke", "smoke", ChannelKind::Custom, 0, 10, 2});
  m.channels.push_back({"light", "light", ChannelKind::Custom, 0, 1, 0.5});
  for (Extreme& e : m.extremes) e.coords.push_back(0), e.coords.push_back(0);
  Scene s = oneHouse();
  s.instances[0].values = {{"channel:light", 0.9}};
  Timeline t;
  t.tracks = {track("i1", "channel:smoke", 0, 8, 4)};
  EvaluatedFrame f = evaluateFrame({m}, s, t, 1);
  ASSERT_EQ(f.instances.size(), 1u);
  ASSERT_EQ(f.instances[0].coords.size(), 4u);
  EXPECT_DOUBLE_EQ(f.instances[0].coords[2], 2);
  EXPECT_DOUBLE_EQ(f.instances[0].coords[3], 0.9);
  s.instances[0].values.clear();
  EXPECT_DOUBLE_EQ(evaluateFrame({m}, s, t, 1).instances[0].coords[3], 0.5);
}

TEST(FrameEval, the_evaluator_gives_the_same_frames_as_the_one_shot_call) {
  const DocumentModel m = house();
  FrameEvaluator ev;
  ev.setModels({m});
  for (double frame : {3.0, 17.5, 0.0, 24.0}) {
    EvaluatedFrame once = evaluateFrame({m}, oneHouse(), cameraSweep(24), frame);
    const EvaluatedFrame& kept = ev.evaluate(oneHouse(), cameraSweep(24), frame);
    EXPECT_EQ(kept.drawing, once.drawing) << frame;
    ASSERT_EQ(kept.instances.size(), once.instances.size());
    EXPECT_EQ(kept.instances[0].coords, once.instances[0].coords);
  }
}

}  // namespace ink
