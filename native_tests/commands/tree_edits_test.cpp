// The trees' edits (core/commands/tree_edits.hpp): each one undo step that applies and reverts
// exactly; refusals change nothing and say why (rules with their line and column); the saved
// assignment kept current by every edit that changes a skeleton or the repository's sizes.
#include <gtest/gtest.h>

#include "core/anim/camera_output.hpp"
#include "core/anim/projection.hpp"

#include "core/commands/model_edits.hpp"
#include "core/commands/tree_edits.hpp"
#include "core/doc/history.hpp"
#include "native_tests/commands/undo_check.hpp"
#include "core/doc/tree_in_project.hpp"
#include "core/tree/tree_presets.hpp"

namespace ink {

namespace {

Stroke line(const std::string& id) {
  Stroke s;
  s.id = id;
  s.path.points = {{0, 0}, {0, -10}, {0, -20}, {0, -30}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

/// Two drawn models (a branch and a leaf, roles not yet set) and nothing else.
Document repositoryDocument() {
  Document doc;
  for (const char* id : {"m1", "m2"}) {
    DocumentModel m = makeDocumentModel(id, id == std::string("m1") ? "branch" : "leaf");
    m.extremes.push_back({std::string("e") + id, {0, 0}, {line(std::string("s") + id)}});
    doc.models.push_back(m);
  }
  doc.nextId = 10;
  return doc;
}

const DocumentModel& modelNamed(const Document& doc, const std::string& id) { return doc.models[*modelIndex(doc.models, id)]; }

std::string addedTree(Document& doc, History& h, const char* preset = "oak") {
  EditPlan p = planAddTree(doc, preset);
  EXPECT_TRUE(p.ok()) << p.error();
  if (!p) return {};
  test::commitAndCheckUndo(doc, h, p);
  return p.value().id;
}

}  // namespace

TEST(TreeEdits, adding_a_tree_makes_a_tree_model_and_an_instance_in_the_field_in_one_step) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  const DocumentModel& tree = modelNamed(doc, id);
  EXPECT_TRUE(tree.tree.isTree);
  EXPECT_EQ(tree.name, "Tree 1");
  EXPECT_EQ(tree.tree.preset, "oak");
  EXPECT_EQ(tree.tree.rules, treePreset("oak")->rules);
  EXPECT_TRUE(tree.extremes.empty());
  EXPECT_EQ(tree.channels.size(), 2u);
  ASSERT_EQ(doc.scene.instances.size(), 1u);
  const Instance& in = doc.scene.instances[0];
  EXPECT_EQ(in.modelId, id);
  // Its foot on the field's vertical middle, a third of the field's height up from its bottom,
  // deeper than the rest plane so the crown fits.
  const ProjectedPoint foot = project(cameraView(doc.scene.camera), in.position);
  ASSERT_TRUE(foot.inFront);
  EXPECT_NEAR(foot.picture.x, kFieldCentre.x, 1e-6);
  EXPECT_NEAR(foot.picture.y, kFieldCentre.y + kFieldHeight / 6, 1e-6);
  EXPECT_GT(in.position.z, 0);
  EXPECT_EQ(h.undoCount(), 1u);
  EXPECT_EQ(modelNamed(doc, addedTree(doc, h, "pine")).name, "Tree 2");
  EXPECT_FALSE(planAddTree(doc, "palm").ok());
  EXPECT_EQ(planAddTree(doc, "palm").error(), "no tree preset \"palm\" (the presets: deciduous, pine, spruce, oak, bush)");
}

TEST(TreeEdits, rules_that_do_not_read_are_refused_with_their_line_and_column_and_nothing_changes) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  RulesPlan bad = planSetTreeRules(doc, id, "axiom: A\np1: A -> F(1,2,3)");
  ASSERT_FALSE(bad.plan.ok());
  ASSERT_TRUE(bad.error.has_value());
  EXPECT_EQ(bad.error->line, 2);
  EXPECT_EQ(bad.error->column, 10);
  EXPECT_TRUE(bad.plan.error().starts_with("line 2, column 10: ")) << bad.plan.error();
  RulesPlan tooBig = planSetTreeRules(doc, id, "depth: 40\naxiom: F\np1: F -> FF");
  ASSERT_FALSE(tooBig.plan.ok());
  EXPECT_FALSE(tooBig.error.has_value());
  EXPECT_NE(tooBig.plan.error().find("the limit of 250,000 modules"), std::string::npos) << tooBig.plan.error();
  RulesPlan huge = planSetTreeRules(doc, id, std::string(1'000'000, 'F'));
  ASSERT_FALSE(huge.plan.ok());
  EXPECT_NE(huge.plan.error().find("longer than 200000 characters"), std::string::npos) << huge.plan.error();
  EXPECT_FALSE(planSetTreeRules(doc, "m1", "axiom: F").plan.ok()) << "m1 is not a tree";
}

TEST(TreeEdits, new_rules_grow_again_in_one_step) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  RulesPlan ok = planSetTreeRules(doc, id, "open len = 50\naxiom: F(len) [ +F ] F");
  test::commitAndCheckUndo(doc, h, ok.plan);
  EXPECT_EQ(modelNamed(doc, id).tree.rules, "open len = 50\naxiom: F(len) [ +F ] F");
}

TEST(TreeEdits, settings_are_each_checked_and_a_refusal_changes_nothing) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  auto refusal = [&](TreeSettingsChange c) {
    EditPlan p = planSetTreeSettings(doc, id, c);
    EXPECT_FALSE(p.ok());
    return p.ok() ? std::string() : p.error();
  };
  TreeSettingsChange c;
  c.depth = -2;
  EXPECT_EQ(refusal(c), "the depth (-1: the rules' own) is -1 to 100, not -2");
  c = {}, c.depth = 2.5;
  EXPECT_EQ(refusal(c), "the depth (-1: the rules' own) is a whole number");
  c = {}, c.trunkWidth = std::nan("");
  EXPECT_EQ(refusal(c), "the trunk width (tree px) must be a number");
  c = {}, c.tipWidth = 1e308;
  EXPECT_EQ(refusal(c), "the tip width (tree px) is 0 to 10000, not 1e+308");
  c = {}, c.seed = "abc";
  EXPECT_EQ(refusal(c), "a seed is a whole number from 0 to 18446744073709551615, not \"abc\"");
  c = {}, c.detail = 3;
  EXPECT_NE(refusal(c).find("the level of detail"), std::string::npos);
  c = {}, c.windStrength = 91;
  EXPECT_EQ(refusal(c), "the wind strength (degrees) is 0 to 90, not 91");
  c = {}, c.open = {{"nothing", 2}};
  EXPECT_NE(refusal(c).find("nothing"), std::string::npos);
  c = {}, c.depth = 40;
  EXPECT_NE(refusal(c).find("modules"), std::string::npos) << "depth 40 passes the module limit";
  EXPECT_EQ(refusal({}), "no tree setting given");
  EXPECT_EQ(h.undoCount(), 1u);

  c = {};
  c.seed = "18446744073709551615", c.depth = 6, c.foliageOrder = 1, c.trunkWidth = 30, c.tipWidth = 1.5;
  c.widthExponent = 1.5, c.foliageScale = 0.5, c.detail = 0, c.windStrength = 20, c.windDirection = -30, c.windGusts = 2;
  test::commitAndCheckUndo(doc, h, planSetTreeSettings(doc, id, c));
  const TreeSpec& t = modelNamed(doc, id).tree;
  EXPECT_EQ(t.seed, 18'446'744'073'709'551'615ull);
  EXPECT_EQ(t.depth, 6);
  EXPECT_EQ(t.foliageOrder, 1);
  EXPECT_EQ(t.widths, (AgeWidths{1.5, 30, 1.5}));
  EXPECT_EQ(t.foliageScale, 0.5);
  EXPECT_EQ(t.detail, FoliageDetail::GlobalOutline);
  EXPECT_EQ(t.wind, (TreeWind{20, -30, 2}));
  EXPECT_EQ(h.undoCount(), 2u);
}

TEST(TreeEdits, a_new_seed_is_another_one_step_and_regrows_the_assignment) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  test::commitAndCheckUndo(doc, h, planSetTreeRole(doc, "m1", TreeRole::Branch));
  const TreeSpec before = modelNamed(doc, id).tree;
  EditPlan p = planNewTreeSeed(doc, id);
  test::commitAndCheckUndo(doc, h, p);
  const TreeSpec& after = modelNamed(doc, id).tree;
  EXPECT_NE(after.seed, before.seed);
  EXPECT_EQ(p.value().id, seedText(after.seed));
  EXPECT_GE(after.seed, 1u);
  EXPECT_LE(after.seed, 999'999u);
}

TEST(TreeEdits, roles_make_the_repository_and_keep_every_assignment_current) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  EXPECT_TRUE(modelNamed(doc, id).tree.assignment.branchElement.empty()) << "no branch drawing yet: sticks";
  test::commitAndCheckUndo(doc, h, planSetTreeRole(doc, "m1", TreeRole::Branch));
  const TreeSpec withBranch = modelNamed(doc, id).tree;
  Result<TreeSkeleton> grown = growTree(withBranch);
  ASSERT_TRUE(grown.ok());
  EXPECT_EQ(withBranch.assignment.branchElement.size(), grown.value().branches.size());
  EXPECT_EQ(withBranch.assignedBranches, 1u);
  EXPECT_EQ(withBranch.assignedFoliage, 0u);
  for (std::int32_t f : withBranch.assignment.foliageElement) EXPECT_EQ(f, kNoFoliage);

  // Foliage added: the branch elements stay as they were (two streams of the seed).
  test::commitAndCheckUndo(doc, h, planSetTreeRole(doc, "m2", TreeRole::Foliage));
  const TreeSpec withFoliage = modelNamed(doc, id).tree;
  EXPECT_EQ(withFoliage.assignment.branchElement, withBranch.assignment.branchElement);
  EXPECT_EQ(withFoliage.assignedFoliage, 1u);
  EXPECT_TRUE(std::any_of(withFoliage.assignment.foliageElement.begin(), withFoliage.assignment.foliageElement.end(),
                          [](std::int32_t f) { return f == 0; }));
  EXPECT_TRUE(assignmentFits(withFoliage, grown.value().branches.size(), repositorySizes(doc.models)));

  // A repository element deleted: the same edit makes the assignment again.
  test::commitAndCheckUndo(doc, h, planDeleteModel(doc, "m2"));
  EXPECT_EQ(modelNamed(doc, id).tree.assignedFoliage, 0u);
  EXPECT_EQ(modelNamed(doc, id).tree.assignment, withBranch.assignment);

  EXPECT_FALSE(planSetTreeRole(doc, id, TreeRole::Branch).ok()) << "a tree is no repository element";
  EXPECT_EQ(planSetTreeRole(doc, id, TreeRole::Branch).error(),
            "a tree cannot be an element of the tree repository: draw a branch or foliage as a model of its own");
}

TEST(TreeEdits, deleting_a_tree_deletes_its_instances_and_their_keys) {
  Document doc = repositoryDocument();
  History h;
  const std::string id = addedTree(doc, h);
  doc.timeline.tracks.push_back({{doc.scene.instances[0].id, "tree:detail"}, {Key{}}});
  test::commitAndCheckUndo(doc, h, planDeleteModel(doc, id));
  EXPECT_TRUE(doc.scene.instances.empty());
  EXPECT_TRUE(doc.timeline.tracks.empty());
}

}  // namespace ink
