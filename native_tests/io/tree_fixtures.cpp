#include "tree_fixtures.hpp"

#include "core/doc/tree_in_project.hpp"
#include "core/tree/tree_presets.hpp"
#include "motion_path_fixtures.hpp"

namespace ink::test {

DocumentModel treeModelOfBush() {
  DocumentModel m = makeDocumentModel("m900", "Tree 1");
  TreeSpec& t = m.tree;
  t.isTree = true;
  t.preset = "bush";
  t.rules = "open spread = 22.5\n" + std::string(treePreset("bush")->rules);
  t.seed = 18'446'744'073'709'551'615ull;  // 2^64 - 1: a seed a double could not hold
  t.depth = 4;
  t.open = {{"spread", 30.25}};
  t.foliageOrder = 1;
  t.widths = {1.5, 30.125, 1.25};
  t.foliageScale = 0.75;
  t.detail = FoliageDetail::BranchOutlines;
  t.wind = {12.5, -45, 1.25};
  return m;
}

Document formatEightDocument() {
  Document d = formatSevenDocument();
  d.models.at(0).treeRole = TreeRole::Foliage;
  d.models.at(1).treeRole = TreeRole::Branch;
  DocumentModel tree = treeModelOfBush();
  Result<TreeSkeleton> grown = growTree(tree.tree);
  if (grown) assignAgain(tree.tree, grown.value(), repositorySizes(d.models));
  d.models.push_back(std::move(tree));
  d.scene.instances.push_back({"i901", "m900", {0, 240, 1500}, {}, {}});
  Track detail{{"i901", "tree:detail"}, {}};
  Key a, b;
  a.frame = 0, a.value = 0, a.interpolation = KeyInterpolation::Hold;
  b.frame = 12, b.value = 2, b.interpolation = KeyInterpolation::Hold;
  detail.keys = {a, b};
  Track wind{{"i901", "tree:wind.strength"}, {}};
  a.value = 5, a.interpolation = KeyInterpolation::Linear;
  b.value = 20;
  wind.keys = {a, b};
  d.timeline.tracks.push_back(detail);
  d.timeline.tracks.push_back(wind);
  d.nextId = std::max<std::uint64_t>(d.nextId, 902);
  return d;
}

}  // namespace ink::test
