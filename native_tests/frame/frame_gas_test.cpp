// Gaseous phenomena in the frame evaluation (dissertation Listing 9.1): a phenomenon
// instance draws its particles and never its path, consecutive phenomena in depth order are
// sorted and drawn together, a model instance between them splits them, and a frame evaluated
// cold is exactly the frame played to.
#include <gtest/gtest.h>

#include <set>

#include "core/frame/frame_evaluator.hpp"
#include "native_tests/gas/gas_models.hpp"

namespace ink {
namespace {

using gas_test::phenomenonModel;

Instance placed(std::string id, std::string model, glm::dvec3 at) {
  Instance i;
  i.id = std::move(id);
  i.modelId = std::move(model);
  i.position = at;
  return i;
}

const EvaluatedInstance& byId(const EvaluatedFrame& f, const std::string& id) {
  for (const EvaluatedInstance& i : f.instances)
    if (i.instanceId == id) return i;
  ADD_FAILURE() << "no instance " << id;
  return f.instances.front();
}

TEST(FrameGas, a_phenomenon_draws_its_particles_never_its_path) {
  std::vector<DocumentModel> models = {phenomenonModel("smoke", {}), gas_test::puffModel("puff")};
  Scene scene;
  scene.instances = {placed("s", "smoke", {0, 0, 0})};
  const EvaluatedFrame bare = evaluateFrame(models, scene, Timeline{}, 13);
  ASSERT_EQ(bare.instances.size(), 1u);
  EXPECT_EQ(bare.instances[0].particles, 11u);  // born at 0, 0.05, ... 0.5 s (frame 13 at 24 fps: 0.54 s)
  EXPECT_EQ(bare.instances[0].strokeCount, 0u);  // no components: nothing drawn, not the path
  EXPECT_TRUE(bare.drawing.empty());

  models[0].gas.components = {"puff"};
  const EvaluatedFrame puffs = evaluateFrame(models, scene, Timeline{}, 13);
  EXPECT_EQ(puffs.instances[0].particles, 11u);
  EXPECT_EQ(puffs.instances[0].strokeCount, 33u);  // per puff: outline, interior, curl
  for (const Stroke& s : puffs.drawing) {
    EXPECT_NE(s.id, "smoke.a");
    EXPECT_NE(s.id, "smoke.b");
  }
  // Particles rise between the boundaries from the instance's origin (the path is up, -y).
  for (const Stroke& s : puffs.drawing)
    if (s.id == "curl") {
      const std::vector<double> box = gas_test::boxOf({s}, 0, 1);
      EXPECT_GE((box[0] + box[2]) / 2, -20 - 1e-6);
      EXPECT_LE((box[0] + box[2]) / 2, 20 + 1e-6);
      EXPECT_LE(box[3], 30);
      EXPECT_GE(box[1], -230);
    }
}

TEST(FrameGas, a_phenomenon_without_its_boundaries_or_with_unusable_components_draws_nothing) {
  DocumentModel noPath = phenomenonModel("smoke", {"puff"});
  noPath.gas.boundaryB = "missing";
  DocumentModel self = phenomenonModel("self", {"self", "smoke", "nobody", "tree"});
  DocumentModel tree = makeDocumentModel("tree", "tree");
  tree.tree.isTree = true;
  const std::vector<DocumentModel> models = {noPath, self, tree, gas_test::puffModel("puff")};
  Scene scene;
  scene.instances = {placed("n", "smoke", {0, 0, 0}), placed("s", "self", {0, 0, 0})};
  const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 13);
  EXPECT_EQ(byId(f, "n").particles, 0u);
  EXPECT_EQ(byId(f, "s").particles, 11u);  // its path is fine; its components are none
  EXPECT_TRUE(f.drawing.empty());
}

// Two phenomena side by side, one of puffs and one of drops, 1 px apart in depth: their
// particles' depths (the volume is 40 px deep) interleave, and so do their strokes.
TEST(FrameGas, particles_of_consecutive_phenomena_are_sorted_together) {
  std::vector<DocumentModel> models = {phenomenonModel("smoke", {"puff"}), phenomenonModel("water", {"drop"}),
                                       gas_test::puffModel("puff"), gas_test::dropModel("drop")};
  models[0].gas.outlines = models[1].gas.outlines = GasOutlines::Each;
  models[0].gas.bucketDepth = 1;
  Scene scene;
  scene.instances = {placed("s", "smoke", {0, 0, 0}), placed("w", "water", {10, 0, 1})};
  const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 20);
  ASSERT_EQ(f.instances.size(), 2u);
  EXPECT_EQ(f.instances[0].instanceId, "w");  // the deeper one first
  const std::size_t particles = f.instances[0].particles + f.instances[1].particles;
  EXPECT_EQ(particles, 34u);  // 17 each: born at 0 .. 0.8 s (frame 20: 0.83 s)
  // The block's strokes all count as its first instance's.
  EXPECT_EQ(f.instances[0].strokeCount, f.drawing.size());
  EXPECT_EQ(f.instances[1].strokeCount, 0u);
  EXPECT_EQ(f.drawing.size(), 17u * 2 + 17u);  // each puff its cloud and curl, each drop its one stroke
  bool dropAfterPuff = false, puffAfterDrop = false;
  for (std::size_t k = 1; k < f.drawing.size(); ++k) {
    dropAfterPuff |= f.drawing[k].id == "drop" && f.drawing[k - 1].id == "curl";
    puffAfterDrop |= f.drawing[k].id == "cloud" && f.drawing[k - 1].id == "drop";
  }
  EXPECT_TRUE(dropAfterPuff);
  EXPECT_TRUE(puffAfterDrop);
}

TEST(FrameGas, a_model_instance_between_two_phenomena_splits_their_block) {
  const std::vector<DocumentModel> models = {phenomenonModel("smoke", {"puff"}), gas_test::puffModel("puff"),
                                             gas_test::dropModel("drop")};
  Scene scene;
  scene.instances = {placed("near", "smoke", {0, 0, -200}), placed("m", "drop", {0, 0, 0}),
                     placed("far", "smoke", {0, 0, 200})};
  const EvaluatedFrame f = evaluateFrame(models, scene, Timeline{}, 13);
  ASSERT_EQ(f.instances.size(), 3u);
  EXPECT_EQ(f.instances[0].instanceId, "far");
  EXPECT_EQ(f.instances[1].instanceId, "m");
  EXPECT_EQ(f.instances[2].instanceId, "near");
  EXPECT_EQ(f.instances[0].strokeCount, 33u);  // 11 puffs: outline, interior, curl
  EXPECT_EQ(f.instances[1].strokeCount, 1u);
  EXPECT_EQ(f.instances[2].strokeCount, 33u);
  EXPECT_EQ(f.drawing[f.instances[1].firstStroke].id, "drop");
  EXPECT_EQ(f.instances[2].firstStroke, 34u);
}

TEST(FrameGas, a_frame_evaluated_cold_is_exactly_the_frame_played_to) {
  std::vector<DocumentModel> models = {phenomenonModel("smoke", {"puff"}), gas_test::puffModel("puff")};
  models[0].gas.orientationDeviation = 25;
  models[0].gas.speedDeviation = 0.3;
  Scene scene;
  scene.instances = {placed("s", "smoke", {30, 40, 100})};
  scene.camera.orientation = {20, -10, 5};
  FrameEvaluator played;
  played.setModels(models);
  for (int f = 0; f < 40; ++f) played.evaluate(scene, Timeline{}, f);
  const EvaluatedFrame fortyPlayed = played.evaluate(scene, Timeline{}, 40);
  const EvaluatedFrame cold = evaluateFrame(models, scene, Timeline{}, 40);
  ASSERT_GT(cold.drawing.size(), 0u);
  EXPECT_EQ(cold.drawing, fortyPlayed.drawing);
  EXPECT_EQ(cold.instances[0].particles, fortyPlayed.instances[0].particles);
  played.evaluate(scene, Timeline{}, 7);  // a jump back and forth again
  EXPECT_EQ(played.evaluate(scene, Timeline{}, 40).drawing, cold.drawing);
  EXPECT_NE(played.evaluate(scene, Timeline{}, 41).drawing, cold.drawing);  // and time moves
}

}  // namespace
}  // namespace ink
