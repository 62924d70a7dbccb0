// A tree instance's look keyed by name ("tree:detail", "tree:wind.*"): parsed, listed only for
// tree models, read at the tree model's own values when unkeyed, and the look at a frame clamped
// to the ranges the file checks keys against.
#include <cmath>

#include <gtest/gtest.h>

#include "core/doc/keyable.hpp"
#include "core/doc/tree_keyable.hpp"

namespace ink {
namespace {

DocumentModel windyTree() {
  DocumentModel m = makeDocumentModel("m1", "Tree 1");
  m.tree.isTree = true;
  m.tree.detail = FoliageDetail::BranchOutlines;
  m.tree.wind = {12.5, 90, 1.5};
  return m;
}

}  // namespace

TEST(TreeKeyable, the_four_names_parse_as_a_tree_level_and_near_misses_do_not) {
  for (const char* name : {"tree:detail", "tree:wind.strength", "tree:wind.direction", "tree:wind.gusts"}) {
    auto k = parseKeyable(name);
    ASSERT_TRUE(k) << name;
    EXPECT_EQ(k->level, Keyable::Level::Tree);
    EXPECT_EQ(k->id, name);
  }
  for (const char* bad : {"tree:", "tree:wind", "tree:wind.speed", "tree:Detail", "trees:detail"})
    EXPECT_FALSE(parseKeyable(bad)) << bad;
}

TEST(TreeKeyable, only_instances_of_a_tree_list_them_after_their_other_names) {
  const std::vector<std::string> names = instanceKeyableProperties(windyTree());
  const std::vector<std::string> tail(names.end() - 4, names.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"tree:detail", "tree:wind.strength", "tree:wind.direction", "tree:wind.gusts"}));
  DocumentModel plain = makeDocumentModel("m2", "ball");
  for (const std::string& n : instanceKeyableProperties(plain)) EXPECT_FALSE(n.starts_with("tree:")) << n;
}

TEST(TreeKeyable, unkeyed_values_are_the_tree_models_own) {
  const DocumentModel tree = windyTree();
  Instance in;
  EXPECT_EQ(readInstanceProperty(in, "tree:detail", &tree), 1.0);
  EXPECT_EQ(readInstanceProperty(in, "tree:wind.strength", &tree), 12.5);
  EXPECT_EQ(readInstanceProperty(in, "tree:wind.direction", &tree), 90.0);
  EXPECT_EQ(readInstanceProperty(in, "tree:wind.gusts", &tree), 1.5);
  in.values = {{"tree:wind.strength", 30}};
  EXPECT_EQ(readInstanceProperty(in, "tree:wind.strength", &tree), 30.0);
  const DocumentModel plain = makeDocumentModel("m2", "ball");
  EXPECT_FALSE(readInstanceProperty(Instance{}, "tree:detail", &plain).has_value());
  EXPECT_FALSE(readInstanceProperty(Instance{}, "tree:detail").has_value());
}

TEST(TreeKeyable, the_look_at_a_frame_rounds_the_detail_and_clamps_what_is_out_of_range) {
  const DocumentModel tree = windyTree();
  Instance in;
  EXPECT_EQ(treeLookOf(in, tree.tree), (TreeLook{FoliageDetail::BranchOutlines, {12.5, 90, 1.5}}));
  in.values = {{"tree:detail", 0.4}, {"tree:wind.strength", 500}, {"tree:wind.gusts", std::nan("")}};
  const TreeLook look = treeLookOf(in, tree.tree);
  EXPECT_EQ(look.detail, FoliageDetail::GlobalOutline);
  EXPECT_EQ(look.wind.strength, 90);
  EXPECT_EQ(look.wind.gusts, 1.5) << "NaN keeps the rest value";
  in.values = {{"tree:detail", 1.6}};
  EXPECT_EQ(treeLookOf(in, tree.tree).detail, FoliageDetail::EveryElement);
  in.values = {{"tree:detail", -7}};
  EXPECT_EQ(treeLookOf(in, tree.tree).detail, FoliageDetail::GlobalOutline);
}

}  // namespace ink
