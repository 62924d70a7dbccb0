// The studio's trees (docs/trees.md, "In the project"): the presets, adding a tree, what the
// Trees panel shows of one, its rules, settings and seed, and a model's part in the tree
// repository. Each edit is planned in core/commands/tree_edits and committed as one undo step.
#include "core/doc/tree_in_project.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_names.hpp"
#include "core/tree/derivation.hpp"
#include "core/tree/lsystem_reader.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/tree/turtle.hpp"

namespace ink {

std::vector<TreePresetInfo> Studio::treePresets() const {
  std::vector<TreePresetInfo> out;
  for (const TreePreset& p : ink::treePresets())
    out.push_back({std::string(p.id), std::string(p.name), std::string(p.source)});
  return out;
}

Result<std::string> Studio::addTree(const std::string& presetId) {
  return done(editor_.commitEdit(planAddTree(document(), presetId)));
}

Result<TreeInfo> Studio::treeInfo(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  if (!m->tree.isTree) return refuse("model " + modelId + " is not a tree");
  const TreeSpec& t = m->tree;
  TreeInfo info;
  info.preset = t.preset;
  info.rules = t.rules;
  info.seed = seedText(t.seed);
  info.depth = t.depth;
  info.foliageOrder = t.foliageOrder;
  info.trunkWidth = t.widths.trunk;
  info.tipWidth = t.widths.tip;
  info.widthExponent = t.widths.exponent;
  info.foliageScale = t.foliageScale;
  info.detail = int(t.detail);
  info.windStrength = t.wind.strength;
  info.windDirection = t.wind.direction;
  info.windGusts = t.wind.gusts;
  const RepositorySizes sizes = repositorySizes(document().models);
  info.repositoryBranches = int(sizes.branches);
  info.repositoryFoliage = int(sizes.foliage);
  info.sticks = sizes.branches == 0;
  LSystemReading read = readLSystem(t.rules);
  if (!read.system) {
    info.problem = read.system.error();
    return info;
  }
  const LSystem& system = read.system.value();
  info.rulesDepth = system.depth;
  for (const OpenValue& o : system.open) {
    double v = o.defaultValue;
    for (const auto& [name, value] : t.open)
      if (name == o.name) v = value;
    info.open.push_back({o.name, v});
  }
  // Derived and drawn here rather than by growTree: the panel shows the string's length too.
  DeriveOptions options;
  options.seed = t.seed;
  if (t.depth >= 0) options.depth = t.depth;
  for (const auto& [name, value] : t.open) options.open.push_back({name, value});
  Result<ModuleString> derived = derive(system, options);
  if (!derived) {
    info.problem = derived.error();
    return info;
  }
  info.modules = int(derived.value().size());
  Result<TreeSkeleton> skeleton = interpret(derived.value(), system.turtle);
  if (!skeleton) {
    info.problem = skeleton.error();
    return info;
  }
  info.branches = int(skeleton.value().branches.size());
  info.oldestAge = skeleton.value().oldestAge();
  info.highestOrder = skeleton.value().highestOrder();
  return info;
}

TreeRulesOutcome Studio::setTreeRules(const std::string& modelId, const std::string& text) {
  RulesPlan p = planSetTreeRules(document(), modelId, text);
  TreeRulesOutcome out;
  if (p.error) out.line = p.error->line, out.column = p.error->column;
  Result<std::string> r = done(editor_.commitEdit(std::move(p.plan)));
  out.ok = r.ok();
  out.error = r.error();
  return out;
}

Result<> Studio::setTreeSettings(const std::string& modelId, const TreeSettingsChange& change) {
  return done(editor_.commitEdit(planSetTreeSettings(document(), modelId, change))).withoutValue();
}

Result<std::string> Studio::newTreeSeed(const std::string& modelId) {
  return done(editor_.commitEdit(planNewTreeSeed(document(), modelId)));
}

Result<> Studio::setTreeRole(const std::string& modelId, std::string_view role) {
  Result<TreeRole> r = parseNamed(role, {TreeRole::None, TreeRole::Branch, TreeRole::Foliage}, "a tree role");
  if (!r) return r.refusal();
  return done(editor_.commitEdit(planSetTreeRole(document(), modelId, r.value()))).withoutValue();
}

std::string Studio::treeRole(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  return std::string(toName(m ? m->treeRole : TreeRole::None));
}

}  // namespace ink
