// Trees in the frame evaluation: a tree model's instance drawn from the repository's models
// beside an ordinary instance, placed as a model instance is, keyed (detail, wind), grown once
// per change of its growth, its branch order kept like a rigged instance's, its memory reused.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/anim/track_property.hpp"
#include "core/anim/projection.hpp"
#include "core/anim/rotation.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/tree/tree_growth.hpp"
#include "core/tree/tree_look.hpp"
#include "native_tests/tree/tree_models.hpp"

namespace ink {
namespace {

DocumentModel treeModel(std::string id, std::string rules, FoliageDetail detail = FoliageDetail::EveryElement) {
  DocumentModel m = makeDocumentModel(std::move(id), "Tree");
  m.tree.isTree = true;
  m.tree.rules = std::move(rules);
  m.tree.foliageOrder = 1;
  m.tree.detail = detail;
  m.tree.widths = {2, 16, 1};
  return m;
}

// A model whose one curve is a vertical line 100 px up from its origin.
DocumentModel lineModel() {
  DocumentModel m = makeDocumentModel("line", "line");
  Extreme x;
  x.id = "e";
  x.coords = {0, 0};
  x.curves = {tree_test::curve("l", {{0, 0}, {0, -100.0 / 3}, {0, -200.0 / 3}, {0, -100}}, 2)};
  m.extremes.push_back(x);
  return m;
}

Instance instanceOf(std::string id, std::string model, glm::dvec3 at) {
  Instance i;
  i.id = std::move(id);
  i.modelId = std::move(model);
  i.position = at;
  return i;
}

const char* kFork = "axiom: F(100) [ +(30) F(60) ] [ -(30) F(60) ]\n";

TEST(FrameTrees, a_tree_and_a_model_instance_at_one_spot_draw_at_one_spot) {
  // No branch drawing: the tree is sticks, its trunk a line from its foot 100 px up.
  const std::vector<DocumentModel> models = {lineModel(), treeModel("tree", "axiom: F(100)\n")};
  Scene scene;
  scene.instances = {instanceOf("m", "line", {40, 30, 250}), instanceOf("t", "tree", {40, 30, 250})};
  scene.camera.position = {-60, -20, -900};
  scene.camera.orientation = {8, -5, 3};
  const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 0);
  ASSERT_EQ(f.instances.size(), 2u);
  const EvaluatedInstance& tree = f.instances[0].instanceId == "t" ? f.instances[0] : f.instances[1];
  const EvaluatedInstance& line = f.instances[0].instanceId == "t" ? f.instances[1] : f.instances[0];
  ASSERT_EQ(tree.strokeCount, 1u);
  ASSERT_EQ(line.strokeCount, 1u);
  const Stroke& stick = f.drawing[tree.firstStroke];
  const Stroke& l = f.drawing[line.firstStroke];
  EXPECT_NEAR(glm::length(stick.path.points.front() - l.path.points.front()), 0, 1e-9) << "the feet";
  // The model's drawing lies in the screen-aligned plane, the tree's trunk in the scene: with
  // the camera turned they differ by the plane's tilt only, a little at the top.
  EXPECT_NEAR(glm::length(stick.path.points.back() - l.path.points.back()), 0, 2.5);
  EXPECT_TRUE(tree.coords.empty());
  EXPECT_TRUE(tree.partOrder.empty());
  EXPECT_EQ(tree.depth, line.depth) << "the depth of its origin";
  // With the rest camera both are in the picture plane: exactly one spot.
  scene.camera = Camera{};
  const EvaluatedFrame rest = evaluateFrame(models, scene, Timeline{}, 0);
  EXPECT_NEAR(glm::length(rest.drawing[0].path.points.back() - rest.drawing[1].path.points.back()), 0, 1e-9);
}

struct Forest {
  std::vector<DocumentModel> models = {tree_test::branchModel("b"), tree_test::foliageModel("f"), lineModel(),
                                       treeModel("tree", kFork)};
  Scene scene;
  Timeline timeline;
  Forest() {
    scene.instances = {instanceOf("near", "line", {-150, 0, 0}), instanceOf("t", "tree", {100, 60, 400})};
    timeline.frameCount = 48;
  }
};

TEST(FrameTrees, a_tree_instance_sorts_among_instances_by_its_origins_depth_and_draws_its_repository) {
  Forest forest;
  const EvaluatedFrame f = evaluateFrame(forest.models, forest.scene, forest.timeline, 0);
  ASSERT_EQ(f.instances.size(), 2u);
  EXPECT_EQ(f.instances[0].instanceId, "t") << "farther: drawn first";
  // Three branches of four curves, two laterals with a cloud and a leaf mark each.
  EXPECT_EQ(f.instances[0].strokeCount, 3u * 4u + 2u * 2u);
  std::set<std::string> ids;
  for (std::size_t k = 0; k < f.instances[0].strokeCount; ++k) ids.insert(f.drawing[k].id);
  EXPECT_EQ(ids, (std::set<std::string>{"body", "left", "right", "bark", "cloud", "leaf"}));
  for (const Stroke& s : f.drawing)
    for (const Vec2& p : s.path.points) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

TEST(FrameTrees, keys_of_the_detail_change_the_drawing_at_their_frames) {
  Forest forest;
  Track t;
  t.target = {"t", kTreeDetailProperty};
  Key a, b;
  a.frame = 0, a.value = 2;
  b.frame = 10, b.value = 0;
  t.keys = {a, b};
  forest.timeline.tracks.push_back(t);
  FrameEvaluator ev;
  ev.setModels(forest.models);
  const std::size_t every = ev.evaluate(forest.scene, forest.timeline, 0).instances[0].strokeCount;
  const std::size_t global = ev.evaluate(forest.scene, forest.timeline, 10).instances[0].strokeCount;
  EXPECT_EQ(every, 3u * 4u + 2u * 2u) << "every element whole, leaf marks too";
  EXPECT_EQ(global, 3u * 4u + 2u * 2u) << "two outlines and two interiors, no leaf marks";
  const EvaluatedFrame& g = ev.evaluate(forest.scene, forest.timeline, 10);
  EXPECT_FALSE(g.drawing[3 * 4].style.fill.has_value()) << "after the branches: an outline";
  EXPECT_EQ(g.drawing[3 * 4 + 2].path.widths[0], 0) << "then the interiors";
  // The same frames from a tree whose rest detail is each: identical drawings.
  Forest keyedless;
  keyedless.models[3].tree.detail = FoliageDetail::GlobalOutline;
  const EvaluatedFrame want = evaluateFrame(keyedless.models, keyedless.scene, keyedless.timeline, 10);
  EXPECT_EQ(ev.evaluate(forest.scene, forest.timeline, 10).drawing, want.drawing);
}

TEST(FrameTrees, wind_keys_move_the_tree_with_time_and_a_frame_is_pure) {
  Forest forest;
  setInstanceValue(forest.scene.instances[1], kTreeWindStrengthProperty, 25);
  FrameEvaluator ev;
  ev.setModels(forest.models);
  const EvaluatedFrame f3 = ev.evaluate(forest.scene, forest.timeline, 3);
  const EvaluatedFrame f4 = ev.evaluate(forest.scene, forest.timeline, 4);
  EXPECT_NE(f3.drawing, f4.drawing) << "the wind blows";
  // Scrubbing back to frame 3 after forgetting the orders gives the frame as opened there.
  ev.forgetOrders();
  EXPECT_EQ(ev.evaluate(forest.scene, forest.timeline, 3).drawing, f3.drawing);
  EXPECT_EQ(evaluateFrame(forest.models, forest.scene, forest.timeline, 3).drawing, f3.drawing);
  // Drawn aside (an onion skin) changes nothing of the frame on show.
  (void)ev.evaluateAside(forest.scene, forest.timeline, 30);
  EXPECT_EQ(ev.evaluate(forest.scene, forest.timeline, 3).drawing, f3.drawing);
}

TEST(FrameTrees, a_tree_is_grown_again_only_when_its_rules_seed_depth_or_open_values_change) {
  Forest forest;
  FrameEvaluator ev;
  ev.setModels(forest.models);
  EXPECT_EQ(ev.treesGrown(), 1u);
  forest.models[2].name = "renamed";  // an unrelated model edit
  forest.models[3].tree.foliageScale = 2;  // a look, not the growth
  forest.models[3].tree.wind.strength = 4;
  ev.setModels(forest.models);
  EXPECT_EQ(ev.treesGrown(), 1u);
  forest.models[3].tree.seed = 99;
  ev.setModels(forest.models);
  EXPECT_EQ(ev.treesGrown(), 2u);
  forest.models[3].tree.rules = "axiom: F(50)\n";
  ev.setModels(forest.models);
  EXPECT_EQ(ev.treesGrown(), 3u);
  EXPECT_EQ(ev.evaluate(forest.scene, forest.timeline, 0).instances[0].strokeCount, 4u) << "one branch now";
  // Rules that do not grow draw nothing, and the evaluator stays sound.
  forest.models[3].tree.rules = "axiom: F(\n";
  ev.setModels(forest.models);
  EXPECT_EQ(ev.evaluate(forest.scene, forest.timeline, 0).instances[0].strokeCount, 0u);
}

TEST(FrameTrees, a_saved_assignment_is_used_while_it_fits_and_made_again_when_it_does_not) {
  Forest forest;
  forest.models.insert(forest.models.begin() + 1, tree_test::branchModel("b2", 1));
  TreeSpec& spec = forest.models[4].tree;
  const TreeSkeleton s = growTree(spec).value();
  // Every branch saved with the second branch drawing: the knobblier one.
  spec.assignment = assignElements(s, 2, 1, {spec.seed, spec.foliageOrder}).value();
  std::fill(spec.assignment.branchElement.begin(), spec.assignment.branchElement.end(), 1u);
  spec.assignedBranches = 2, spec.assignedFoliage = 1;
  EXPECT_EQ(currentAssignment(spec, s, 2, 1), spec.assignment);
  EXPECT_NE(currentAssignment(spec, s, 3, 1), spec.assignment) << "the repository grew: made again";
  EXPECT_EQ(currentAssignment(spec, s, 3, 1).branchElement.size(), s.branches.size());
  TreeSpec stale = spec;
  stale.assignment.branchElement.pop_back();
  EXPECT_EQ(currentAssignment(stale, s, 2, 1), assignElements(s, 2, 1, {spec.seed, spec.foliageOrder}).value());
}

TEST(FrameTrees, playing_reuses_the_frames_memory) {
  Forest forest;
  setInstanceValue(forest.scene.instances[1], kTreeWindStrengthProperty, 10);
  FrameEvaluator ev;
  ev.setModels(forest.models);
  // Warm up, then the buffers of the strokes drawn are the same ones frame after frame (they
  // pass between the drawing and the tree's scratch, so take two frames as one period).
  for (int f = 0; f < 4; ++f) (void)ev.evaluate(forest.scene, forest.timeline, f);
  const auto buffers = [&](const EvaluatedFrame& e) {
    std::multiset<const void*> b;
    for (const Stroke& s : e.drawing) b.insert(s.path.points.data());
    return b;
  };
  const auto at4 = buffers(ev.evaluate(forest.scene, forest.timeline, 4));
  (void)ev.evaluate(forest.scene, forest.timeline, 5);
  const auto at6 = buffers(ev.evaluate(forest.scene, forest.timeline, 6));
  EXPECT_EQ(at4, at6);
}

// Every level of detail over a camera orbit; a tree instance's orientation.


DocumentModel oakModel(FoliageDetail detail) {
  DocumentModel m = makeDocumentModel("oak", "Oak");
  m.tree.isTree = true;
  m.tree.rules = treePreset("oak")->rules;
  m.tree.foliageOrder = 3;
  m.tree.detail = detail;
  m.tree.widths = {2, 26, 1};
  return m;
}

DocumentModel stickTree() {
  DocumentModel m = makeDocumentModel("stick", "Stick");
  m.tree.isTree = true;
  m.tree.rules = "axiom: F(100)\n";
  return m;
}

Instance treeAt(std::string model, glm::dvec3 at, Orientation o = {}) {
  Instance i;
  i.id = "t";
  i.modelId = std::move(model);
  i.position = at;
  i.orientation = o;
  return i;
}

bool finite(const Stroke& s) {
  for (const Vec2& p : s.path.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  for (float w : s.path.widths)
    if (!std::isfinite(w) || w < 0) return false;
  return true;
}

// Frames 0..30 of an orbit, the oak seen a little from above, at each level of detail: the two
// outline levels once drew their outlines as closed unfilled strokes, each a hole in every
// interior around it (the oak orbit example ran out of wasm memory at frame 5).
TEST(FrameTreeDetail, every_level_draws_thirty_frames_of_an_orbit_with_no_stroke_cutting_holes) {
  for (FoliageDetail detail : {FoliageDetail::GlobalOutline, FoliageDetail::BranchOutlines, FoliageDetail::EveryElement}) {
    const std::vector<DocumentModel> models = {tree_test::branchModel("b0"), tree_test::branchModel("b1", 1),
                                               tree_test::foliageModel("f0"), tree_test::foliageModel("f1", 1),
                                               oakModel(detail)};
    FrameEvaluator evaluator;
    evaluator.setModels(models);
    Scene scene;
    scene.instances = {treeAt("oak", {0, 0, 0})};
    Timeline timeline;
    timeline.frameCount = 31;
    std::size_t least = SIZE_MAX;
    for (int f = 0; f <= 30; ++f) {
      scene.camera.orientation = {12.0 * f, -10, 0};
      scene.camera.position = glm::dvec3(0, -300, 0) - 1800.0 * rotationOf(scene.camera.orientation)[2];
      const EvaluatedFrame& frame = evaluator.evaluate(scene, timeline, f);
      least = std::min(least, frame.drawing.size());
      for (std::size_t k = 0; k < frame.drawing.size(); ++k) {
        const Stroke& s = frame.drawing[k];
        ASSERT_TRUE(finite(s)) << "detail " << int(detail) << ", frame " << f << ", stroke " << k;
        ASSERT_TRUE(!s.closed || s.style.fill.has_value())
            << "an unfilled closed stroke cuts holes; detail " << int(detail) << ", frame " << f << ", stroke " << k;
      }
    }
    EXPECT_GT(least, 2000u) << "the oak drawn with its foliage at detail " << int(detail);
  }
}

// Base and tip of the one-branch tree's stick, seen by the rest camera.
std::pair<Vec2, Vec2> trunkInPicture(Orientation o) {
  Scene scene;
  scene.instances = {treeAt("stick", {0, 0, 600}, o)};
  const EvaluatedFrame f = evaluateFrame({stickTree()}, scene, Timeline{}, 0);
  EXPECT_EQ(f.drawing.size(), 1u);
  if (f.drawing.empty()) return {};
  return {f.drawing[0].path.points.front(), f.drawing[0].path.points.back()};
}

TEST(FrameTreeDetail, pitch_tips_a_tree_towards_the_camera_and_yaw_and_roll_turn_it_as_a_model) {
  const auto [base, tip] = trunkInPicture({});
  EXPECT_NEAR(tip.x, base.x, 1e-9);
  EXPECT_LT(tip.y, base.y - 50) << "upright: the tip above the foot";
  // Tipped 45 degrees about the scene's X axis: shorter in the picture, still vertical.
  const auto [base45, tip45] = trunkInPicture({0, 45, 0});
  EXPECT_NEAR(tip45.x, base45.x, 1e-6) << "pitch must not lean the trunk sideways";
  EXPECT_LT(tip45.y, base45.y - 20);
  EXPECT_LT(base45.y - tip45.y, 0.9 * (base.y - tip.y));
  // Tipped 90 degrees: the trunk points along the line of sight, foot and tip nearly one point.
  const auto [base90, tip90] = trunkInPicture({0, 90, 0});
  EXPECT_LT(glm::length(tip90 - base90), 0.2 * (base.y - tip.y));
  // Yaw turns it about the vertical: a vertical trunk stays where it is.
  const auto [baseYaw, tipYaw] = trunkInPicture({60, 0, 0});
  EXPECT_NEAR(glm::length(tipYaw - tip), 0, 1e-6);
  EXPECT_NEAR(glm::length(baseYaw - base), 0, 1e-6);
  // Roll turns it in the picture plane, clockwise on screen (+y down): the tip goes right.
  const auto [baseRoll, tipRoll] = trunkInPicture({0, 0, 30});
  EXPECT_GT(tipRoll.x, baseRoll.x + 20);
}

// Off the optical axis a tipped trunk does lean in the picture: its top, nearer the camera,
// spreads out from the axis (a real 3D branch in perspective; a model's flat drawing has no
// depth to show it). The examples' cameras put the optical axis at the field's top-left
// corner, so there a tree tipped -60 degrees leans towards that corner.
TEST(FrameTreeDetail, off_the_optical_axis_a_tipped_trunk_leans_as_perspective_says) {
  Scene scene;
  scene.instances = {treeAt("stick", {300, 0, 600}, {0, 45, 0})};
  const EvaluatedFrame f = evaluateFrame({stickTree()}, scene, Timeline{}, 0);
  ASSERT_EQ(f.drawing.size(), 1u);
  const CameraView view = cameraView(scene.camera);
  const Vec2 tip = project(view, glm::dvec3(300, 0, 600) + rotateX(45) * glm::dvec3(0, -100, 0)).picture;
  EXPECT_NEAR(glm::length(f.drawing[0].path.points.back() - tip), 0, 1e-6);
  EXPECT_GT(tip.x, f.drawing[0].path.points.front().x + 5) << "away from the axis, at x = 0";
}

}  // namespace
}  // namespace ink
