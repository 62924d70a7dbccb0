// Saving format 8's trees: a tree model's "tree" (its rules, seed, depth, open values, look,
// wind at rest and the saved assignment) and a repository element's "treeRole", each only when
// there is one, on the grids treeOnFile puts them: what this writes, the reader accepts.
#include <algorithm>

#include "core/doc/tree_in_project.hpp"
#include "core/io/file_quantities.hpp"
#include "core/io/project_writer_parts.hpp"

namespace ink::io {

TreeSpec treeOnFile(const TreeSpec& t) {
  if (!t.isTree) return TreeSpec{};
  TreeSpec out = t;
  out.depth = std::clamp(t.depth, int(kTreeDepthRange.lo), int(kTreeDepthRange.hi));
  out.foliageOrder = std::clamp(t.foliageOrder, int(kFoliageOrderRange.lo), int(kFoliageOrderRange.hi));
  for (auto& [name, v] : out.open) v = onGrid(v, kOpenValue);
  out.widths = {onGrid(t.widths.tip, kTreeWidth), onGrid(t.widths.trunk, kTreeWidth),
                onGrid(t.widths.exponent, kWidthExponent)};
  out.foliageScale = onGrid(t.foliageScale, kFoliageScale);
  out.wind = {onGrid(t.wind.strength, kWindStrength), onGrid(t.wind.direction, kDegrees),
              onGrid(t.wind.gusts, kWindGusts)};
  return out;
}

void writeTree(TextOut& out, const DocumentModel& m) {
  if (!m.tree.isTree) {
    if (m.treeRole != TreeRole::None) {
      out.raw(",\"treeRole\":");
      out.string(toName(m.treeRole));
    }
    return;
  }
  const TreeSpec t = treeOnFile(m.tree);
  out.raw(",\n\"tree\":{\"preset\":");
  out.string(t.preset);
  out.raw(",\"seed\":");
  out.string(seedText(t.seed));
  out.raw(",\"depth\":");
  out.integer(t.depth);
  out.raw(",\"open\":{");
  for (std::size_t i = 0; i < t.open.size(); ++i) {
    if (i) out.raw(",");
    out.string(t.open[i].first);
    out.raw(":");
    out.quantity(t.open[i].second, kOpenValue);
  }
  out.raw("},\"foliageOrder\":");
  out.integer(t.foliageOrder);
  out.raw(",\"widths\":{\"tip\":");
  out.quantity(t.widths.tip, kTreeWidth);
  out.raw(",\"trunk\":");
  out.quantity(t.widths.trunk, kTreeWidth);
  out.raw(",\"exponent\":");
  out.quantity(t.widths.exponent, kWidthExponent);
  out.raw("},\"foliageScale\":");
  out.quantity(t.foliageScale, kFoliageScale);
  out.raw(",\"detail\":");
  out.string(toName(t.detail));
  out.raw(",\"wind\":{\"strength\":");
  out.quantity(t.wind.strength, kWindStrength);
  out.raw(",\"direction\":");
  out.quantity(t.wind.direction, kDegrees);
  out.raw(",\"gusts\":");
  out.quantity(t.wind.gusts, kWindGusts);
  out.raw("},\n\"assignment\":{\"forBranches\":");
  out.integer(t.assignedBranches);
  out.raw(",\"forFoliage\":");
  out.integer(t.assignedFoliage);
  out.raw(",\"branches\":[");
  for (std::size_t i = 0; i < t.assignment.branchElement.size(); ++i) {
    if (i) out.raw(",");
    out.integer(t.assignment.branchElement[i]);
  }
  out.raw("],\"foliage\":[");
  for (std::size_t i = 0; i < t.assignment.foliageElement.size(); ++i) {
    if (i) out.raw(",");
    out.integer(t.assignment.foliageElement[i]);
  }
  out.raw("]},\n\"rules\":");
  out.string(t.rules);
  out.raw("}");
}

}  // namespace ink::io
