// Paint on approximate 3D objects in the frame (dissertation Listing 5.1, bottom: "for each
// sorted primitive, draw primitive, then its particles"): each stroke of paint is one stroke of
// the frame right after its primitive in the in-between's drawing order, placed with the
// instance, in-betweened between the extremes, and the same whether played to or scrubbed to.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frame/frame_evaluator.hpp"
#include "native_tests/approx/paint_fixtures.hpp"

namespace ink {
namespace frame_approx_t {

using namespace paint_test;

Stroke line(std::string id, double y, bool visible = true) {
  Stroke s;
  s.id = std::move(id);
  const float w[4] = {3, 3, 3, 3}, a[4] = {1, 1, 1, 1};
  s.path.append({{Vec2{-60, y}, Vec2{-20, y}, Vec2{20, y}, Vec2{60, y}}}, w, a);
  s.visible = visible;
  return s;
}

SurfaceParticle onBall(double x, double y) {
  SurfaceParticle p;
  const double z = -std::sqrt(40.0 * 40.0 - x * x - y * y);
  p.position = glm::vec3(x, y, z);
  p.normal = glm::vec3(x / 40, y / 40, z / 40);
  p.radius = 2;
  return p;
}

PaintStroke paintOn(std::string id, std::string primitive, double x) {
  PaintStroke p;
  p.id = std::move(id);
  p.primitive = std::move(primitive);
  p.style.brush.kind = BrushKind::Air;
  p.particles = {onBall(x, -5), onBall(x + 4, 0), onBall(x + 8, 5)};
  return p;
}

// Curves A, B, C drawn in that order at turn 0 and as C, B, A at turn 90; a ball; paint on A,
// on B and on top. The second extreme turns the model's roll by 20 degrees.
DocumentModel paintedModel(bool hideB = false) {
  DocumentModel m = makeDocumentModel("m", "painted");
  Channel turn;
  turn.id = "turn", turn.name = "turn", turn.min = 0, turn.max = 90;
  m.channels.push_back(turn);
  Extreme e0, e1;
  e0.id = "e0", e0.coords = {0, 0, 0};
  e1.id = "e1", e1.coords = {0, 0, 90};
  e0.curves = {line("A", -30), line("B", 0, !hideB), line("C", 30)};
  e1.curves = {line("C", 30), line("B", 0, !hideB), line("A", -30)};
  m.extremes = {e0, e1};
  m.approx.objects = {ellipseObject("ball", {0, 0}, 40, 40)};
  m.approx.poses = {poseOf("e0", Transform3{}), poseOf("e1", turnedBy(0, 0, 20))};
  m.approx.paint = {paintOn("pB", "B", -10), paintOn("pTop", "", 0), paintOn("pA", "A", 10)};
  return m;
}

Instance turnedTo(double turn, glm::dvec3 at = {0, 0, 0}) {
  Instance i;
  i.id = "i1";
  i.modelId = "m";
  i.position = at;
  i.values = {{"channel:turn", turn}};
  return i;
}

std::vector<std::string> idsOf(const EvaluatedFrame& f) {
  std::vector<std::string> out;
  for (const Stroke& s : f.drawing) out.push_back(s.id);
  return out;
}

using Ids = std::vector<std::string>;

TEST(FrameApprox, paint_is_drawn_right_after_its_primitive_and_on_top_without_one) {
  const std::vector<DocumentModel> models{paintedModel()};
  Scene scene;
  scene.instances = {turnedTo(0)};
  const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 0);
  EXPECT_EQ(idsOf(f), (Ids{"A", "pA", "B", "pB", "C", "pTop"}));
  ASSERT_EQ(f.instances.size(), 1u);
  EXPECT_EQ(f.instances[0].strokeCount, 6u);
  for (const Stroke& s : f.drawing)
    if (s.id[0] == 'p') {
      EXPECT_TRUE(s.path.points.empty());
      EXPECT_EQ(s.paintDabs.size(), 3u) << s.id;
    } else {
      EXPECT_TRUE(s.paintDabs.empty());
    }
}

TEST(FrameApprox, a_change_of_drawing_order_between_extremes_moves_the_paint_with_its_primitive) {
  const std::vector<DocumentModel> models{paintedModel()};
  Scene scene;
  scene.instances = {turnedTo(90)};
  EXPECT_EQ(idsOf(evaluateFrame(models, scene, Timeline{}, 0)), (Ids{"C", "B", "pB", "A", "pA", "pTop"}));
  scene.instances = {turnedTo(70)};  // nearer the second extreme: its order
  EXPECT_EQ(idsOf(evaluateFrame(models, scene, Timeline{}, 0)), (Ids{"C", "B", "pB", "A", "pA", "pTop"}));
}

TEST(FrameApprox, a_hidden_primitive_still_gives_its_place) {
  const std::vector<DocumentModel> models{paintedModel(true)};
  Scene scene;
  scene.instances = {turnedTo(0)};
  EXPECT_EQ(idsOf(evaluateFrame(models, scene, Timeline{}, 0)), (Ids{"A", "pA", "pB", "C", "pTop"}));
  scene.instances = {turnedTo(90)};
  EXPECT_EQ(idsOf(evaluateFrame(models, scene, Timeline{}, 0)), (Ids{"C", "pB", "A", "pA", "pTop"}));
}

TEST(FrameApprox, paint_is_placed_with_the_instance_and_in_betweened_between_the_extremes) {
  const std::vector<DocumentModel> models{paintedModel()};
  Scene scene;
  const auto dabsAt = [&](double turn, glm::dvec3 at, const std::string& id) {
    scene.instances = {turnedTo(turn, at)};
    const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 0);
    for (const Stroke& s : f.drawing)
      if (s.id == id) return std::make_pair(s.paintDabs, f.drawing[0].path.points[0]);
    ADD_FAILURE() << "no " << id;
    return std::make_pair(std::vector<PaintDab>{}, Vec2{});
  };
  const auto [here, curveHere] = dabsAt(0, {0, 0, 0}, "pB");
  const auto [there, curveThere] = dabsAt(0, {300, -120, 0}, "pB");
  ASSERT_EQ(here.size(), 3u);
  ASSERT_EQ(there.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(there[k].x - here[k].x, curveThere.x - curveHere.x, 1e-3) << "moved as its curves";
    EXPECT_NEAR(there[k].y - here[k].y, curveThere.y - curveHere.y, 1e-3);
  }
  const auto [first, a] = dabsAt(0, {0, 0, 0}, "pTop");
  const auto [second, b] = dabsAt(90, {0, 0, 0}, "pTop");
  const auto [middle, c] = dabsAt(45, {0, 0, 0}, "pTop");
  ASSERT_EQ(middle.size(), 3u);
  ASSERT_EQ(first.size(), 3u);
  ASSERT_EQ(second.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(middle[k].x, 0.5 * (first[k].x + second[k].x), 1e-3) << "blended in 2D like control points";
    EXPECT_NEAR(middle[k].y, 0.5 * (first[k].y + second[k].y), 1e-3);
    EXPECT_GT(std::hypot(second[k].x - first[k].x, second[k].y - first[k].y), 1) << "the roll moved it";
  }
}

TEST(FrameApprox, a_frame_scrubbed_to_is_the_frame_played_to) {
  const std::vector<DocumentModel> models{paintedModel()};
  Scene scene;
  scene.instances = {turnedTo(0)};
  Timeline timeline;
  timeline.frameCount = 91;
  Track t;
  t.target = {"i1", "channel:turn"};
  Key k0, k1;
  k0.frame = 0, k0.value = 0;
  k1.frame = 90, k1.value = 90;
  t.keys = {k0, k1};
  timeline.tracks = {t};
  FrameEvaluator played;
  played.setModels(models);
  for (int f = 0; f < 60; ++f) played.evaluate(scene, timeline, f);
  const EvaluatedFrame& now = played.evaluate(scene, timeline, 60);
  const EvaluatedFrame cold = evaluateFrame(models, scene, timeline, 60);
  EXPECT_EQ(now.drawing, cold.drawing);
  EXPECT_EQ(idsOf(now), (Ids{"C", "B", "pB", "A", "pA", "pTop"}));
  // Back to the start: the memory reused, the same frame as a cold one.
  EXPECT_EQ(played.evaluate(scene, timeline, 0).drawing, evaluateFrame(models, scene, timeline, 0).drawing);
}

TEST(FrameApprox, objects_are_built_again_only_when_what_they_are_built_from_changed) {
  std::vector<DocumentModel> models{paintedModel()};
  FrameEvaluator ev;
  ev.setModels(models);
  EXPECT_EQ(ev.objectsBuilt(), 1u);
  models[0].approx.paint[0].particles.pop_back();  // an edit of the paint only
  models[0].extremes[0].curves[0].style.color.r = 0.5f;
  ev.setModels(models);
  EXPECT_EQ(ev.objectsBuilt(), 1u);
  models[0].approx.objects[0].depth = 0.5;
  ev.setModels(models);
  EXPECT_EQ(ev.objectsBuilt(), 2u);
  Scene scene;
  scene.instances = {turnedTo(0)};
  EXPECT_EQ(ev.evaluate(scene, Timeline{}, 0).drawing.size(), 6u);
}

TEST(FrameApprox, a_model_with_objects_but_no_paint_draws_only_its_curves) {
  DocumentModel bare = paintedModel();
  bare.approx.paint.clear();
  Scene scene;
  scene.instances = {turnedTo(0)};
  EXPECT_EQ(idsOf(evaluateFrame({bare}, scene, Timeline{}, 0)), (Ids{"A", "B", "C"}));
}

}  // namespace frame_approx_t
}  // namespace ink
