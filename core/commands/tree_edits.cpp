#include "core/commands/tree_edits.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/camera_output.hpp"
#include "core/anim/projection.hpp"
#include "core/doc/tree_in_project.hpp"
#include "core/doc/tree_keyable.hpp"
#include "core/tree/lsystem_reader.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/tree/tree_random.hpp"

namespace ink {

namespace {

Result<const DocumentModel*> treeModel(const Document& doc, const std::string& modelId) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  if (!doc.models[*i].tree.isTree) return refuse("model " + modelId + " is not a tree");
  return &doc.models[*i];
}

/// One SetTree step from the model as it is to `after`, its assignment made again for `grown`.
EditPlan treeEdit(const Document& doc, const DocumentModel& m, TreeSpec after, const TreeSkeleton* grown,
                  std::string label) {
  if (grown) assignAgain(after, *grown, repositorySizes(doc.models));
  PlannedEdit p;
  p.edit = modelEdit(doc, {step::SetTree{m.id, m.tree, std::move(after), m.treeRole, m.treeRole}}, std::move(label));
  return p;
}

/// "" when `v` is a whole number in `r`.
std::string notWhole(double v, const TreeSettingRange& r) {
  if (std::string why = outsideRange(v, r); !why.empty()) return why;
  if (v != std::floor(v)) return std::string(r.what) + " is a whole number";
  return {};
}

/// "Tree N" with the smallest N no model is named.
std::string freshTreeName(const Document& doc) {
  for (int n = 1;; ++n) {
    std::string name = "Tree " + std::to_string(n);
    if (std::none_of(doc.models.begin(), doc.models.end(), [&](const DocumentModel& m) { return m.name == name; }))
      return name;
  }
}

/// Where a tree of `skeleton` stands so the camera sees its foot a third up from the bottom of
/// the field, below the centre, and the whole tree inside the field.
glm::dvec3 standingPlace(const Camera& camera, const TreeSkeleton& skeleton) {
  double top = 0, side = 0;  // tree px: the highest point (up is -y) and the farthest sideways
  for (const Branch& b : skeleton.branches)
    for (const glm::dvec3& p : {b.base, b.tip}) top = std::max(top, -p.y), side = std::max(side, std::abs(p.x));
  const CameraView view = cameraView(camera);
  // The field in picture px: kFieldHeight tall around kFieldCentre, as wide as the output's aspect.
  const double height = kFieldHeight;
  const double width = height * std::max(16, camera.output.width) / std::max(16, camera.output.height);
  // Depth at which the tree is 60% of the field's height (and 90% of its width at most).
  const double fit = std::max(top / (0.6 * height), 2 * side / (0.9 * width));
  const double depth = std::max(100.0, view.focalLength * fit);
  const double z = camera.position.z + depth;
  // Its foot on the field's vertical middle, a third of the field's height up from the bottom.
  const Vec2 foot{kFieldCentre.x, kFieldCentre.y + height / 6};
  if (auto at = pictureToPlane(view, foot, z)) return {at->x, at->y, z};
  return {camera.position.x, camera.position.y + height / 6, 0};
}

}  // namespace

bool TreeSettingsChange::empty() const {
  return !seed && !depth && !foliageOrder && !trunkWidth && !tipWidth && !widthExponent && !foliageScale && !detail &&
         !windStrength && !windDirection && !windGusts && open.empty();
}

EditPlan planAddTree(const Document& doc, std::string_view presetId) {
  const TreePreset* preset = treePreset(presetId);
  if (!preset) {
    std::string ids;
    for (const TreePreset& p : treePresets()) ids += (ids.empty() ? "" : ", ") + std::string(p.id);
    return refuse("no tree preset \"" + std::string(presetId) + "\" (the presets: " + ids + ")");
  }
  Document ids;
  ids.nextId = doc.nextId;
  DocumentModel m = makeDocumentModel(ids.newId('m'), freshTreeName(doc));
  m.tree.isTree = true;
  m.tree.preset = std::string(preset->id);
  m.tree.rules = std::string(preset->rules);
  Result<TreeSkeleton> grown = growTree(m.tree);
  if (!grown) return refuse("the preset " + std::string(preset->id) + " does not grow: " + grown.error());
  assignAgain(m.tree, grown.value(), repositorySizes(doc.models));
  Instance in;
  in.id = ids.newId('i');
  in.modelId = m.id;
  in.position = standingPlace(doc.scene.camera, grown.value());
  PlannedEdit p;
  p.id = m.id;
  p.edit = modelEdit(doc, {step::InsertModel{doc.models.size(), std::move(m)}}, "Add tree");
  p.edit.nextIdAfter = ids.nextId;
  p.edit.sceneBefore = doc.scene;
  p.edit.sceneAfter = doc.scene;
  p.edit.sceneAfter->instances.push_back(std::move(in));
  return p;
}

RulesPlan planSetTreeRules(const Document& doc, const std::string& modelId, const std::string& text) {
  Result<const DocumentModel*> m = treeModel(doc, modelId);
  if (!m) return {m.refusal(), std::nullopt};
  LSystemReading read = readLSystem(text);
  if (!read.system) return {read.system.refusal(), read.error};
  TreeSpec after = m.value()->tree;
  after.rules = text;
  // The animator's open values the new rules still have are kept; the others meant nothing now.
  std::erase_if(after.open, [&](const auto& v) {
    const auto& open = read.system.value().open;
    return std::none_of(open.begin(), open.end(), [&](const OpenValue& o) { return o.name == v.first; });
  });
  Result<TreeSkeleton> grown = growTree(after);
  if (!grown) return {refuse("the rules read but do not grow: " + grown.error()), std::nullopt};
  return {treeEdit(doc, *m.value(), std::move(after), &grown.value(), "Tree rules"), std::nullopt};
}

EditPlan planSetTreeSettings(const Document& doc, const std::string& modelId, const TreeSettingsChange& c) {
  Result<const DocumentModel*> m = treeModel(doc, modelId);
  if (!m) return m.refusal();
  if (c.empty()) return refuse("no tree setting given");
  TreeSpec after = m.value()->tree;
  auto check = [](const std::optional<double>& v, const TreeSettingRange& r, bool whole) {
    if (!v) return std::string();
    return whole ? notWhole(*v, r) : outsideRange(*v, r);
  };
  const TreeProperty& detail = *treeProperty("tree:detail");
  const TreeProperty& strength = *treeProperty("tree:wind.strength");
  const TreeProperty& direction = *treeProperty("tree:wind.direction");
  const TreeProperty& gusts = *treeProperty("tree:wind.gusts");
  for (std::string why : {check(c.depth, kTreeDepthRange, true), check(c.foliageOrder, kFoliageOrderRange, true),
                          check(c.trunkWidth, {kTreeWidthRange.lo, kTreeWidthRange.hi, "the trunk width (tree px)"}, false),
                          check(c.tipWidth, {kTreeWidthRange.lo, kTreeWidthRange.hi, "the tip width (tree px)"}, false),
                          check(c.widthExponent, kWidthExponentRange, false),
                          check(c.foliageScale, kFoliageScaleRange, false),
                          check(c.detail, {detail.lo, detail.hi, "the level of detail (0 global outline, 1 per branch, 2 every element)"}, true),
                          check(c.windStrength, {strength.lo, strength.hi, "the wind strength (degrees)"}, false),
                          check(c.windDirection, {direction.lo, direction.hi, "the wind direction (degrees)"}, false),
                          check(c.windGusts, {gusts.lo, gusts.hi, "the gusts (per second)"}, false)})
    if (!why.empty()) return refuse(why);
  for (const auto& [name, value] : c.open)
    if (std::string why = outsideRange(value, kOpenValueRange); !why.empty())
      return refuse("the open value " + name + ": " + why);
  bool grows = false;
  if (c.seed) {
    Result<std::uint64_t> seed = seedOfText(*c.seed);
    if (!seed) return seed.refusal();
    grows |= after.seed != seed.value();
    after.seed = seed.value();
  }
  if (c.depth && int(*c.depth) != after.depth) after.depth = int(*c.depth), grows = true;
  for (const auto& [name, value] : c.open) {
    const std::string& n = name;  // a structured binding cannot be captured (C++20 as clang 14 reads it)
    auto at = std::find_if(after.open.begin(), after.open.end(), [&](const auto& v) { return v.first == n; });
    if (at == after.open.end()) after.open.emplace_back(name, value), grows = true;
    else if (at->second != value) at->second = value, grows = true;
  }
  if (c.foliageOrder && int(*c.foliageOrder) != after.foliageOrder) after.foliageOrder = int(*c.foliageOrder), grows = true;
  if (c.trunkWidth) after.widths.trunk = *c.trunkWidth;
  if (c.tipWidth) after.widths.tip = *c.tipWidth;
  if (c.widthExponent) after.widths.exponent = *c.widthExponent;
  if (c.foliageScale) after.foliageScale = *c.foliageScale;
  if (c.detail) after.detail = FoliageDetail(int(*c.detail));
  if (c.windStrength) after.wind.strength = *c.windStrength;
  if (c.windDirection) after.wind.direction = *c.windDirection;
  if (c.windGusts) after.wind.gusts = *c.windGusts;
  if (!grows) return treeEdit(doc, *m.value(), std::move(after), nullptr, "Tree settings");
  Result<TreeSkeleton> grown = growTree(after);
  if (!grown) return refuse("the tree would not grow so: " + grown.error());
  return treeEdit(doc, *m.value(), std::move(after), &grown.value(), "Tree settings");
}

EditPlan planNewTreeSeed(const Document& doc, const std::string& modelId) {
  Result<const DocumentModel*> m = treeModel(doc, modelId);
  if (!m) return m.refusal();
  TreeSpec after = m.value()->tree;
  // Short seeds an animator can read and type back; drawn from the old one, so replaying the
  // same edits gives the same trees.
  TreeRandom pick = randomAt(after.seed, doc.nextId);
  std::uint64_t seed = after.seed;
  while (seed == after.seed) seed = 1 + pick.below(999'999);
  after.seed = seed;
  Result<TreeSkeleton> grown = growTree(after);
  if (!grown) return refuse("the tree would not grow with a new seed: " + grown.error());
  EditPlan p = treeEdit(doc, *m.value(), std::move(after), &grown.value(), "New seed");
  if (p) p.value().id = seedText(seed);
  return p;
}

EditPlan planSetTreeRole(const Document& doc, const std::string& modelId, TreeRole role) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  const DocumentModel& m = doc.models[*i];
  if (m.tree.isTree && role != TreeRole::None)
    return refuse("a tree cannot be an element of the tree repository: draw a branch or foliage as a model of its own");
  if (m.gas.isGas && role != TreeRole::None)
    return refuse("a phenomenon cannot be an element of the tree repository: its extremes are its path, not a drawing");
  PlannedEdit p;
  p.edit = modelEdit(doc, {step::SetTree{m.id, m.tree, m.tree, m.treeRole, role}}, "Tree repository");
  keepTreeAssignments(doc, p);
  return p;
}

void keepTreeAssignments(const Document& doc, PlannedEdit& p) {
  std::vector<DocumentModel> models = doc.models;
  if (!applySteps(models, p.edit.modelSteps)) return;  // committing refuses it anyway
  const RepositorySizes sizes = repositorySizes(models);
  for (const DocumentModel& m : models) {
    if (!m.tree.isTree || (m.tree.assignedBranches == sizes.branches && m.tree.assignedFoliage == sizes.foliage))
      continue;
    TreeSpec after = m.tree;
    Result<TreeSkeleton> grown = growTree(after);
    if (grown) assignAgain(after, grown.value(), sizes);
    else after.assignment = {}, after.assignedBranches = sizes.branches, after.assignedFoliage = sizes.foliage;
    p.edit.modelSteps.push_back(step::SetTree{m.id, m.tree, std::move(after), m.treeRole, m.treeRole});
  }
}

}  // namespace ink
