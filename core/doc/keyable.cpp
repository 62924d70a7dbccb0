#include "core/doc/keyable.hpp"

#include "core/doc/tree_keyable.hpp"
#include "core/group/group_property.hpp"

namespace ink {

std::optional<Keyable> parseKeyable(std::string_view name) {
  Keyable k;
  if (auto p = parseTrackProperty(name)) {
    k.scene = std::move(*p);
    return k;
  }
  if (std::string_view group = groupOfProperty(name); !group.empty()) {
    k.level = Keyable::Level::Group;
    k.id = std::string(group);
    return k;
  }
  if (treeProperty(name)) {
    k.level = Keyable::Level::Tree;
    k.id = std::string(name);
    return k;
  }
  if (auto bone = parseBoneProperty(name)) {
    k.level = Keyable::Level::Bone;
    k.id = std::string(bone->boneId);
    k.axis = bone->axis;
    return k;
  }
  return std::nullopt;
}

std::vector<std::string> instanceKeyableProperties(const DocumentModel& model) {
  std::vector<std::string> names = instanceKeyableProperties(static_cast<const Model&>(model));
  for (std::string& n : groupKeyableProperties(model.groups)) names.push_back(std::move(n));
  for (std::string& n : boneKeyableProperties(model.skeleton)) names.push_back(std::move(n));
  if (model.tree.isTree)
    for (const TreeProperty& p : treeProperties()) names.emplace_back(p.name);
  return names;
}

std::optional<double> readInstanceProperty(const Instance& instance, std::string_view name,
                                           const DocumentModel* model) {
  const std::optional<Keyable> k = parseKeyable(name);
  if (!k) return std::nullopt;
  if (k->level == Keyable::Level::Scene) return readProperty(instance, k->scene, model);
  if (const double* v = instanceValue(instance, name)) return *v;
  if (!model) return std::nullopt;
  if (k->level == Keyable::Level::Tree)
    return model->tree.isTree ? treeRestValue(model->tree, name) : std::nullopt;
  // A group or bone no one has turned is at rest.
  if (k->level == Keyable::Level::Group) {
    for (const PointGroup& g : model->groups)
      if (g.id == k->id) return 0.0;
    return std::nullopt;
  }
  if (model->skeleton.boneIndex(k->id) != kNoBone) return 0.0;
  return std::nullopt;
}

}  // namespace ink
