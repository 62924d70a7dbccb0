// FrameEvaluator keeps its caches and output memory between frames and writes each in-between
// already placed: its frames must not depend on what it evaluated before, and must equal the
// one-shot evaluation and the in-between placed afterwards.
#include "core/frame/frame_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/inbetween.hpp"

namespace ink {
namespace {

// One curve as seen from (yaw, pitch): `segments` cubics along a wave whose shape, width and
// colour change with the view; every fifth curve closed and filled.
Stroke crowdCurve(int c, double yaw, double pitch, int segments) {
  Stroke s;
  s.id = "c" + std::to_string(c);
  const double turn = std::cos(yaw * M_PI / 180), lift = std::sin(pitch * M_PI / 180);
  auto at = [&](double t) { return Vec2{(t * 60 - 30) * turn + c * 3, 10 * std::sin(t * 6 + c) - 40 * lift * t + c}; };
  for (int k = 0; k < segments; ++k) {
    const double t0 = double(k) / segments, t1 = double(k + 1) / segments;
    const float w[4] = {1.5f + float(c % 3), 2, 2.5f, 1.5f + float(yaw / 90)};
    const float a[4] = {1, 0.8f, 0.9f, 1};
    s.path.append({{at(t0), at(t0 + (t1 - t0) / 3), at(t1 - (t1 - t0) / 3), at(t1)}}, w, a);
  }
  s.style.color = Rgba{float(yaw / 180), 0.2f, float(pitch / 60), 1};
  if (c % 5 == 0) s.closed = true, s.style.fill = Rgba{0.5f, float(pitch / 90), 0.3f, 0.8f};
  return s;
}

// A 3 × 2 grid of extremes (yaw 0/60/120, pitch 0/45) of 12 curves; segment counts differ
// between extremes for some curves, and some curves are hidden in some extremes.
DocumentModel crowdMember(std::string id, BlendMode blend) {
  DocumentModel m = makeDocumentModel(std::move(id), "crowd member");
  m.blend = blend;
  int e = 0;
  for (double yaw : {0.0, 60.0, 120.0})
    for (double pitch : {0.0, 45.0}) {
      Extreme x;
      x.id = "e" + std::to_string(e);
      x.coords = {yaw, pitch};
      for (int c = 0; c < 12; ++c) {
        Stroke s = crowdCurve(c, yaw, pitch, c % 4 == 1 ? 2 + e : 3);
        s.visible = (c + e) % 5 != 0;
        x.curves.push_back(std::move(s));
      }
      m.extremes.push_back(std::move(x));
      ++e;
    }
  return m;
}

Track linearTrack(std::string object, std::string property, double v0, double v1, double last) {
  Track t;
  t.target = {std::move(object), std::move(property)};
  Key a, b;
  a.frame = 0, a.value = v0;
  b.frame = last, b.value = v1;
  t.keys = {a, b};
  return t;
}

// Eight instances of the two models in a row going away from the camera, turned and rolled
// differently; the camera turns and walks forward past the nearest ones, so instances leave
// the view (behind the camera) during the shot.
struct Shot {
  std::vector<DocumentModel> models = {crowdMember("linear", BlendMode::Linear), crowdMember("smooth", BlendMode::Smooth)};
  Scene scene;
  Timeline timeline;
  Shot() {
    for (int i = 0; i < 8; ++i) {
      Instance inst;
      inst.id = "i" + std::to_string(i);
      inst.modelId = i % 2 ? "smooth" : "linear";
      inst.position = {(i % 3 - 1) * 150.0, (i % 2) * 40.0, i * 300.0};
      inst.orientation = {i * 23.0, i * 4.0, i * 11.0};
      scene.instances.push_back(inst);
    }
    timeline.frameCount = 25;
    timeline.tracks = {linearTrack("camera", "yaw", 0, 25, 24), linearTrack("camera", "pitch", 0, -15, 24),
                       linearTrack("camera", "position.z", -1000, 1000, 24),
                       linearTrack("camera", "zoom", 1, 1.5, 24), linearTrack("i2", "yaw", 0, 140, 24),
                       linearTrack("i3", "pitch", 10, 50, 24)};
  }
};

void expectSameFrame(const EvaluatedFrame& got, const EvaluatedFrame& want, double frame) {
  EXPECT_EQ(got.drawing, want.drawing) << "frame " << frame;
  ASSERT_EQ(got.instances.size(), want.instances.size()) << "frame " << frame;
  for (std::size_t k = 0; k < got.instances.size(); ++k) {
    const EvaluatedInstance &a = got.instances[k], &b = want.instances[k];
    EXPECT_EQ(a.instanceId, b.instanceId) << "frame " << frame;
    EXPECT_EQ(a.coords, b.coords) << "frame " << frame;
    EXPECT_EQ(a.depth, b.depth);
    EXPECT_EQ(a.placement.origin, b.placement.origin);
    EXPECT_EQ(a.placement.scale, b.placement.scale);
    EXPECT_EQ(a.placement.roll, b.placement.roll);
    EXPECT_EQ(a.firstStroke, b.firstStroke);
    EXPECT_EQ(a.strokeCount, b.strokeCount);
  }
}

TEST(FrameEvaluator, matches_the_one_shot_evaluation_over_a_whole_shot) {
  const Shot shot;
  FrameEvaluator ev;
  ev.setModels(shot.models);
  std::size_t fewest = 99, most = 0;
  for (double f = 0; f <= 24; f += 1.5) {
    const EvaluatedFrame& kept = ev.evaluate(shot.scene, shot.timeline, f);
    expectSameFrame(kept, evaluateFrame(shot.models, shot.scene, shot.timeline, f), f);
    fewest = std::min(fewest, kept.instances.size()), most = std::max(most, kept.instances.size());
  }
  EXPECT_EQ(most, 8u);
  EXPECT_LT(fewest, most);  // the shot did shrink and regrow the drawing
}

TEST(FrameEvaluator, a_frame_evaluated_again_is_identical_whatever_came_between) {
  const Shot shot;
  FrameEvaluator ev;
  ev.setModels(shot.models);
  const EvaluatedFrame first = ev.evaluate(shot.scene, shot.timeline, 3.25);
  const EvaluatedFrame late = ev.evaluate(shot.scene, shot.timeline, 23);
  EXPECT_NE(late.drawing.size(), first.drawing.size());
  for (double between : {23.0, 0.0, 12.5, 3.25}) {
    ev.evaluate(shot.scene, shot.timeline, between);
    expectSameFrame(ev.evaluate(shot.scene, shot.timeline, 3.25), first, between);
  }
  expectSameFrame(ev.evaluate(shot.scene, shot.timeline, 23), late, 23);
}

TEST(FrameEvaluator, each_instance_is_its_in_between_placed_afterwards) {
  const Shot shot;
  FrameEvaluator ev;
  ev.setModels(shot.models);
  for (double f : {0.0, 9.5, 17.0}) {
    const EvaluatedFrame& frame = ev.evaluate(shot.scene, shot.timeline, f);
    ASSERT_FALSE(frame.instances.empty());
    for (const EvaluatedInstance& pose : frame.instances) {
      const std::string& model = shot.scene.instances[std::size_t(pose.instanceId[1] - '0')].modelId;
      std::vector<Stroke> expected = inbetween(shot.models[model == "smooth"], pose.coords);
      placeDrawing(expected, pose.placement);
      ASSERT_EQ(pose.strokeCount, expected.size());
      const auto first = frame.drawing.begin() + std::ptrdiff_t(pose.firstStroke);
      EXPECT_EQ(std::vector<Stroke>(first, first + std::ptrdiff_t(pose.strokeCount)), expected)
          << pose.instanceId << " at frame " << f;
    }
  }
}

}  // namespace
}  // namespace ink
