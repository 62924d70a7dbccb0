#pragma once
// The edits of the project's trees (docs/trees.md, "In the project"): add a tree (a tree model
// and an instance standing in the camera's field), its rules, its settings, a new seed, and a
// model's part in the tree repository. Every edit that changes a tree's skeleton (rules, seed,
// depth, open values, foliage level) or the repository's sizes makes the affected trees'
// assignments again in the same edit, so the saved assignment always fits (tree_spec.hpp).
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/commands/edit_plan.hpp"
#include "core/tree/rule_text_cursor.hpp"

namespace ink {

/// A tree model named "Tree N" grown from preset `presetId`, and an instance of it whose foot
/// stands below the camera's field centre, on the line a third up from the bottom, deep enough
/// that the whole tree fits the field. The plan's id is the model's.
EditPlan planAddTree(const Document& doc, std::string_view presetId);

/// New rule text for a tree model: refused, nothing changed, when it does not read (`error`
/// then holds its line and column) or does not grow within the module limit.
struct RulesPlan {
  EditPlan plan;
  std::optional<RuleTextError> error;
};
RulesPlan planSetTreeRules(const Document& doc, const std::string& modelId, const std::string& text);

/// Any subset of a tree's settings; each is checked (a number, in its range) and the whole
/// change refused with the first problem. Seeds are decimal text (64 bits).
struct TreeSettingsChange {
  std::optional<std::string> seed;
  std::optional<double> depth, foliageOrder, trunkWidth, tipWidth, widthExponent, foliageScale, detail;
  std::optional<double> windStrength, windDirection, windGusts;
  std::vector<std::pair<std::string, double>> open;  // open values by name (others kept)
  bool empty() const;
};
EditPlan planSetTreeSettings(const Document& doc, const std::string& modelId, const TreeSettingsChange& change);

/// A new seed drawn from the tree's current one (the plan's id is its decimal text).
EditPlan planNewTreeSeed(const Document& doc, const std::string& modelId);

/// Makes a model a branch or foliage element of the repository, or takes it out (None); every
/// tree's assignment follows. Refused on a tree model (a tree is not drawn from extremes).
EditPlan planSetTreeRole(const Document& doc, const std::string& modelId, TreeRole role);

/// After `p`'s model steps: every tree whose saved assignment no longer fits the repository
/// (or its own skeleton) gets it made again, as steps appended to `p`.
void keepTreeAssignments(const Document& doc, PlannedEdit& p);

}  // namespace ink
