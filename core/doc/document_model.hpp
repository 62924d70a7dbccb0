#pragma once
// A model as the document holds it: the level-1 model (channels, parts, extremes, blend), and
// beside it what the higher levels attach to it: level 2's skeleton, level 3's point groups
// trees, gaseous phenomena and approximate 3D objects.
// Each level's code takes only its own part (a Model, a Skeleton, the groups); the document,
// its edits, the file format and frame evaluation see them together.
#include <string>
#include <utility>
#include <vector>

#include "core/approx/approx_spec.hpp"
#include "core/face/emotion_group.hpp"
#include "core/gas/gas_spec.hpp"
#include "core/group/point_group.hpp"
#include "core/model/model.hpp"
#include "core/rig/bone.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

struct DocumentModel : Model {
  DocumentModel() = default;
  /// A level-1 model is a document model with nothing attached (hence not explicit).
  DocumentModel(Model model, Skeleton skeleton = {}, std::vector<PointGroup> groups = {})
      : Model(std::move(model)), skeleton(std::move(skeleton)), groups(std::move(groups)) {}

  /// Level 2: the 3D skeleton carrying the parts (empty: the model is not rigged).
  Skeleton skeleton;
  /// Level 3: named control-point groups (and their hierarchy), the same in every extreme.
  std::vector<PointGroup> groups;
  /// Level 3's trees (chapter 8): a tree model holds its rules and look here; an ordinary model
  /// may be an element of the project's tree repository (a branch or a piece of foliage).
  TreeSpec tree;
  TreeRole treeRole = TreeRole::None;
  /// Level 3's emotion groups (chapter 6) over the model's emotion channels.
  std::vector<EmotionGroup> emotionGroups;
  /// Level 3's gaseous phenomena (chapter 9): a phenomenon model (gas.isGas) holds its
  /// emission, deviations and components here; its extremes hold its animation path.
  GasSpec gas;
  /// Level 3's approximate 3D models (chapter 5): the rounded objects built from the animator's
  /// sketches, how each extreme poses them, and the paint on their surfaces. Empty: none.
  ApproxSpec approx;
  bool operator==(const DocumentModel&) const = default;
};

/// A new model with the two built-in channels and no extremes, nothing attached.
inline DocumentModel makeDocumentModel(std::string id, std::string name) {
  return DocumentModel(makeModel(std::move(id), std::move(name)));
}

}  // namespace ink
