#pragma once
// Every level's track properties of an instance put together: level 1's placement and channels
// (core/anim/track_property.hpp), level 2's bone turns (core/rig/bone_property.hpp) and level
// 3's group angles (core/group/group_property.hpp) and a tree's look (core/doc/tree_keyable.hpp).
// What checks, lists or reads any property of a document's instance goes through here.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/anim/track_property.hpp"
#include "core/doc/document_model.hpp"
#include "core/rig/bone_property.hpp"

namespace ink {

/// A property name of any level, parsed.
struct Keyable {
  enum class Level { Scene, Group, Bone, Tree };
  Level level = Level::Scene;
  TrackProperty scene;  // Level::Scene
  std::string id;       // the group's id (Level::Group), the bone's (Level::Bone), or the tree
                        // property's whole name (Level::Tree: "tree:wind.gusts")
  BoneAxis axis = BoneAxis::Yaw;  // Level::Bone
};

/// The property a name stands for at some level, or nullopt for a name outside every grammar
/// ("group:" or "bone:b1.twist" included).
std::optional<Keyable> parseKeyable(std::string_view name);

/// The names that can be keyed on an instance of `model`: level 1's (placement, custom
/// channels), then one per group of its hierarchy, then yaw, pitch and roll per bone of its
/// skeleton, each in the model's order; of a tree model, then its look ("tree:detail", wind).
std::vector<std::string> instanceKeyableProperties(const DocumentModel& model);

/// An instance's value of any property: level 1's (readProperty), else the value it holds by
/// name, else (when `model` is given) 0 for a group or bone the model has, the tree model's own
/// value for its look; nullopt otherwise.
std::optional<double> readInstanceProperty(const Instance& instance, std::string_view name,
                                           const DocumentModel* model = nullptr);

}  // namespace ink
