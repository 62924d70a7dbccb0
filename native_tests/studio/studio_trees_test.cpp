// The trees through the studio, as the Trees panel drives it: presets, adding a tree, its info,
// rules (refused with line and column, the last good rules kept), settings, seeds, repository
// roles, keys of its look, undo of each, and all of it surviving save and open.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/io/file_quantities.hpp"
#include "core/tree/tree_presets.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {
const ModelInfo* modelInSnapshot(Studio& s, const std::string& id) {
  for (const ModelInfo& m : s.snapshot().document.models.value)
    if (m.id == id) return &m;
  return nullptr;
}
}  // namespace

TEST(StudioTrees, presets_are_listed_with_their_sources) {
  Studio s;
  const std::vector<TreePresetInfo> presets = s.treePresets();
  ASSERT_EQ(presets.size(), treePresets().size());
  EXPECT_EQ(presets[0].id, "deciduous");
  for (const TreePresetInfo& p : presets) {
    EXPECT_FALSE(p.name.empty()) << p.id;
    EXPECT_FALSE(p.source.empty()) << p.id;
  }
}

TEST(StudioTrees, an_added_tree_is_one_undo_step_and_shows_its_info) {
  Studio s;
  Result<std::string> id = s.addTree("pine");
  ASSERT_TRUE(id.ok()) << id.error();
  EXPECT_EQ(s.undoLabel(), "Add tree");
  Result<TreeInfo> info = s.treeInfo(id.value());
  ASSERT_TRUE(info.ok()) << info.error();
  const TreeInfo& t = info.value();
  EXPECT_EQ(t.preset, "pine");
  EXPECT_EQ(t.seed, "1");
  EXPECT_EQ(t.depth, -1);
  EXPECT_EQ(t.rulesDepth, 10);
  EXPECT_EQ(t.branches, 1023);  // docs/trees.md's table
  EXPECT_EQ(t.oldestAge, 10);
  EXPECT_EQ(t.highestOrder, 9);
  EXPECT_GT(t.modules, t.branches);
  EXPECT_TRUE(t.sticks);
  EXPECT_EQ(t.repositoryBranches, 0);
  EXPECT_EQ(t.problem, "");
  const ModelInfo* m = modelInSnapshot(s, id.value());
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->tree);
  EXPECT_EQ(m->treeRole, "none");
  EXPECT_EQ(s.models().at(0).tree, true);
  ASSERT_EQ(s.scene().instances.size(), 1u);
  ASSERT_TRUE(s.undo().ok());
  EXPECT_TRUE(s.document().models.empty());
  EXPECT_TRUE(s.document().scene.instances.empty());
  EXPECT_EQ(s.addTree("palm").error(), "no tree preset \"palm\" (the presets: deciduous, pine, spruce, oak, bush)");
  EXPECT_EQ(s.treeInfo("m404").error(), "no model m404");
}

TEST(StudioTrees, rules_refused_keep_the_last_good_ones_and_say_where) {
  Studio s;
  const std::string id = s.addTree("oak").value();
  const std::string good = s.treeInfo(id).value().rules;
  TreeRulesOutcome bad = s.setTreeRules(id, "axiom: A\np1: A -> +(1,2)");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.line, 2);
  EXPECT_GT(bad.column, 0);
  EXPECT_TRUE(bad.error.starts_with("line 2, column ")) << bad.error;
  EXPECT_EQ(s.treeInfo(id).value().rules, good);
  EXPECT_EQ(s.undoLabel(), "Add tree");
  TreeRulesOutcome limit = s.setTreeRules(id, "depth: 30\naxiom: F\nF -> F F");
  EXPECT_FALSE(limit.ok);
  EXPECT_EQ(limit.line, 0);
  EXPECT_NE(limit.error.find("limit"), std::string::npos) << limit.error;
  TreeRulesOutcome fine = s.setTreeRules(id, "axiom: F [ +F ] [ -F ] F");
  EXPECT_TRUE(fine.ok) << fine.error;
  EXPECT_EQ(s.treeInfo(id).value().branches, 4);
  EXPECT_EQ(s.undoLabel(), "Tree rules");
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.treeInfo(id).value().rules, good);
}

TEST(StudioTrees, settings_seeds_and_roles_are_one_step_each_and_survive_save_and_open) {
  Studio s;
  test::TwoExtremes branch = test::makeTwoExtremes(s);
  const std::string id = s.addTree("bush").value();
  TreeSettingsChange c;
  c.depth = 5, c.foliageOrder = 1, c.trunkWidth = 18, c.windStrength = 15, c.detail = 1;
  ASSERT_TRUE(s.setTreeSettings(id, c).ok());
  EXPECT_EQ(s.undoLabel(), "Tree settings");
  TreeSettingsChange wrong;
  wrong.windGusts = -1;
  EXPECT_EQ(s.setTreeSettings(id, wrong).error(), "the gusts (per second) is 0 to 10, not -1");
  Result<std::string> seed = s.newTreeSeed(id);
  ASSERT_TRUE(seed.ok()) << seed.error();
  EXPECT_EQ(s.treeInfo(id).value().seed, seed.value());
  ASSERT_TRUE(s.setTreeRole(branch.model, "branch").ok());
  EXPECT_EQ(s.treeRole(branch.model), "branch");
  EXPECT_EQ(modelInSnapshot(s, branch.model)->treeRole, "branch");
  EXPECT_FALSE(s.treeInfo(id).value().sticks);
  EXPECT_EQ(s.setTreeRole(id, "branch").error(),
            "a tree cannot be an element of the tree repository: draw a branch or foliage as a model of its own");
  EXPECT_EQ(s.setTreeRole(branch.model, "trunk").error(), "a tree role is 'none', 'branch' or 'foliage', not 'trunk'");
  const std::string instance = s.document().scene.instances.back().id;
  ASSERT_TRUE(s.setValue(instance, "tree:wind.strength", 30, false).ok()) << "a tree's look is keyed, as a channel";
  ASSERT_EQ(s.document().timeline.tracks.size(), 1u);
  EXPECT_EQ(s.propertyValue(instance, "tree:wind.strength").value(), 30);
  EXPECT_EQ(s.propertyValue(instance, "tree:detail").value(), 1) << "unkeyed: the tree's own";
  EXPECT_FALSE(s.setValue(instance, "tree:detail", 5, true).ok()) << "outside 0..2";

  const Document before = s.document();
  Studio reopened;
  ASSERT_TRUE(reopened.openProject(s.saveProject()).ok());
  EXPECT_EQ(reopened.document().models, io::onFileGrid(before).models);
  EXPECT_EQ(reopened.document().models.back().tree, before.models.back().tree);
  EXPECT_EQ(reopened.document().timeline, io::onFileGrid(before).timeline);
  EXPECT_EQ(reopened.treeInfo(id).value(), s.treeInfo(id).value());

  for (int i = 0; i < 4; ++i) ASSERT_TRUE(s.undo().ok()) << i;  // key, role, seed, settings
  EXPECT_EQ(s.treeInfo(id).value().depth, -1);
  EXPECT_TRUE(s.treeInfo(id).value().sticks);
}

TEST(StudioTrees, each_tree_edit_autosaves_the_records_it_changed_and_they_assemble_into_the_project) {
  Studio s;
  test::TwoExtremes branch = test::makeTwoExtremes(s);
  std::map<std::string, std::string> stored;
  std::uint64_t stamp = 0;
  auto write = [&] {
    AutosaveChanges c = s.autosaveChanges(stamp);
    if (c.replaceAll) stored.clear();
    std::vector<std::string> keys;
    for (const io::ProjectRecord& r : c.records) stored[r.key] = r.text, keys.push_back(r.key);
    for (const std::string& k : c.removed) stored.erase(k);
    stamp = c.stamp;
    return keys;
  };
  write();
  const std::string id = s.addTree("oak").value();
  std::vector<std::string> keys = write();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "model:" + id), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "scene"), keys.end());
  ASSERT_TRUE(s.setTreeRole(branch.model, "branch").ok());
  keys = write();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "model:" + branch.model), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "model:" + id), keys.end()) << "its assignment was made again";
  std::vector<io::ProjectRecord> list;
  for (const auto& [key, text] : stored) list.push_back({key, text});
  Result<std::string> assembled = Studio::assembleAutosave(list);
  ASSERT_TRUE(assembled.ok()) << assembled.error();
  EXPECT_EQ(assembled.value(), s.saveProject());
}

TEST(StudioTrees, a_tree_instance_moves_and_a_tree_renames_as_any_instance_and_model) {
  Studio s;
  const std::string id = s.addTree("spruce").value();
  const std::string instance = s.document().scene.instances.at(0).id;
  ASSERT_TRUE(s.setProperty(instance, "position.x", 120).ok());
  EXPECT_EQ(s.document().scene.instances.at(0).position.x, 120);
  const TreeInfo before = s.treeInfo(id).value();
  ASSERT_TRUE(s.renameModel(id, "Spruce by the pond").ok());
  EXPECT_EQ(s.models().at(0).name, "Spruce by the pond");
  EXPECT_EQ(s.treeInfo(id).value(), before) << "renaming leaves the tree as it was";
  ASSERT_TRUE(s.deleteModel(id).ok());
  EXPECT_TRUE(s.document().scene.instances.empty());
}

}  // namespace ink
