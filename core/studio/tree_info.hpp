#pragma once
// The project's trees as the Trees panel shows them (docs/trees.md, "In the project"): plain
// values built from the document, and how rule text that was refused says where.
#include <string>
#include <vector>

#include "core/base/fields.hpp"

namespace ink {

struct TreePresetInfo {
  std::string id, name, source;
  static constexpr auto fields() {
    return std::tuple{field("id", &TreePresetInfo::id), field("name", &TreePresetInfo::name),
                      field("source", &TreePresetInfo::source)};
  }
  bool operator==(const TreePresetInfo&) const = default;
};

/// One of the rules' open values and the value the tree grows with (the animator's, or the
/// rules' default).
struct TreeOpenInfo {
  std::string name;
  double value = 0;
  static constexpr auto fields() { return std::tuple{field("name", &TreeOpenInfo::name), field("value", &TreeOpenInfo::value)}; }
  bool operator==(const TreeOpenInfo&) const = default;
};

struct TreeInfo {
  std::string preset, rules;
  std::string seed;           // decimal text (64 bits)
  int depth = -1;             // -1: the rules' own
  int rulesDepth = 0;         // the depth the rules give
  std::vector<TreeOpenInfo> open;
  int foliageOrder = 0;
  double trunkWidth = 0, tipWidth = 0, widthExponent = 1, foliageScale = 1;  // tree px, branch lengths
  int detail = 2;             // at rest: 0 global outline, 1 per branch, 2 every element
  double windStrength = 0, windDirection = 0, windGusts = 0;  // at rest: degrees, degrees, per second
  int branches = 0, modules = 0, oldestAge = 0, highestOrder = 0;
  int repositoryBranches = 0, repositoryFoliage = 0;
  bool sticks = true;         // drawn as sticks: the repository has no branch drawing
  std::string problem;        // why the tree does not grow ("" when it does: only a loaded file can)
  static constexpr auto fields() {
    return std::tuple{field("preset", &TreeInfo::preset),
                      field("rules", &TreeInfo::rules),
                      field("seed", &TreeInfo::seed),
                      field("depth", &TreeInfo::depth),
                      field("rulesDepth", &TreeInfo::rulesDepth),
                      field("open", &TreeInfo::open),
                      field("foliageOrder", &TreeInfo::foliageOrder),
                      field("trunkWidth", &TreeInfo::trunkWidth),
                      field("tipWidth", &TreeInfo::tipWidth),
                      field("widthExponent", &TreeInfo::widthExponent),
                      field("foliageScale", &TreeInfo::foliageScale),
                      field("detail", &TreeInfo::detail),
                      field("windStrength", &TreeInfo::windStrength),
                      field("windDirection", &TreeInfo::windDirection),
                      field("windGusts", &TreeInfo::windGusts),
                      field("branches", &TreeInfo::branches),
                      field("modules", &TreeInfo::modules),
                      field("oldestAge", &TreeInfo::oldestAge),
                      field("highestOrder", &TreeInfo::highestOrder),
                      field("repositoryBranches", &TreeInfo::repositoryBranches),
                      field("repositoryFoliage", &TreeInfo::repositoryFoliage),
                      field("sticks", &TreeInfo::sticks),
                      field("problem", &TreeInfo::problem)};
  }
  bool operator==(const TreeInfo&) const = default;
};

/// Rule text applied or refused: where it is wrong (line and column from 1; 0 when the rules
/// read but do not grow, e.g. past the module limit).
struct TreeRulesOutcome {
  bool ok = false;
  std::string error;
  int line = 0, column = 0;
  static constexpr auto fields() {
    return std::tuple{field("ok", &TreeRulesOutcome::ok), field("error", &TreeRulesOutcome::error),
                      field("line", &TreeRulesOutcome::line), field("column", &TreeRulesOutcome::column)};
  }
  bool operator==(const TreeRulesOutcome&) const = default;
};

}  // namespace ink
