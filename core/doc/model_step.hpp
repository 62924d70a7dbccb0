#pragma once
// The smallest undoable changes of a project's models, as data. Each step is exactly invertible
// (applyStep then revertStep gives back the same models), so an undoable edit is a short journal
// of steps. Steps that only move or flip a curve hold no stroke; a hidden copy names its source
// curve instead of holding a copy, so a pen stroke in one extreme of an 8-extreme model costs
// one stroke, not eight.
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "core/doc/document_model.hpp"

namespace ink {

/// The small structural part of a document model: everything but its extremes (level 1's
/// header with the skeleton, point groups and emotion groups attached to the model).
struct ModelHeader {
  std::string name;
  std::vector<Channel> channels;
  std::vector<Part> parts;
  BlendMode blend = BlendMode::Linear;
  std::vector<PointGroup> groups;
  Skeleton skeleton;
  std::vector<EmotionGroup> emotionGroups;  // chapter 6's groups over the emotion channels
  bool operator==(const ModelHeader&) const = default;
};
ModelHeader headerOf(const DocumentModel& m);

namespace step {
struct InsertCurve {  // `curve` put in at `index` of the extreme's drawing order
  std::string model, extreme;
  std::size_t index = 0;
  Stroke curve;
  bool operator==(const InsertCurve&) const = default;
};
struct RemoveCurve {  // the curve at `index`, which is `curve`, taken out
  std::string model, extreme;
  std::size_t index = 0;
  Stroke curve;
  bool operator==(const RemoveCurve&) const = default;
};
struct InsertHiddenCopy {  // a hidden copy of curve `curveId` of extreme `source` put in at `index`
  std::string model, extreme, source, curveId;
  std::size_t index = 0;
  bool operator==(const InsertHiddenCopy&) const = default;
};
struct MoveCurve {  // taken out at `from`, put back at `to` (index after taking out)
  std::string model, extreme;
  std::size_t from = 0, to = 0;
  bool operator==(const MoveCurve&) const = default;
};
struct SetVisible {
  std::string model, extreme;
  std::size_t index = 0;
  bool before = true, after = true;
  bool operator==(const SetVisible&) const = default;
};
struct JoinPart {  // curve id put into the part's member list at `index`
  std::string model, part, curveId;
  std::size_t index = 0;
  bool operator==(const JoinPart&) const = default;
};
struct LeavePart {  // the member at `index` (curveId) taken out of the part
  std::string model, part, curveId;
  std::size_t index = 0;
  bool operator==(const LeavePart&) const = default;
};
struct SetHeader {
  std::string model;
  ModelHeader before, after;
  bool operator==(const SetHeader&) const = default;
};
struct SetCoords {
  std::string model, extreme;
  std::vector<double> before, after;
  bool operator==(const SetCoords&) const = default;
};
struct SetPartCoords {  // the parts an extreme was drawn for, and their coords (level 2)
  std::string model, extreme;
  std::vector<PartCoords> before, after;
  bool operator==(const SetPartCoords&) const = default;
};
struct InsertExtreme {
  std::string model;
  std::size_t index = 0;
  Extreme extreme;
  bool operator==(const InsertExtreme&) const = default;
};
struct RemoveExtreme {
  std::string model;
  std::size_t index = 0;
  Extreme extreme;
  bool operator==(const RemoveExtreme&) const = default;
};
/// A tree model's rules and look, or a model's part in the tree repository (chapter 8).
struct SetTree {
  std::string model;
  TreeSpec before, after;
  TreeRole roleBefore = TreeRole::None, roleAfter = TreeRole::None;
  bool operator==(const SetTree&) const = default;
};
/// A phenomenon model's spec (chapter 9): made one, its emission, components and physics.
struct SetGas {
  std::string model;
  GasSpec before, after;
  bool operator==(const SetGas&) const = default;
};
/// A model's approximate 3D objects (chapter 5): objects, poses, paint, silhouette records.
struct SetApprox {
  std::string model;
  ApproxSpec before, after;
  bool operator==(const SetApprox&) const = default;
};
struct InsertModel {
  std::size_t index = 0;
  DocumentModel model;
  bool operator==(const InsertModel&) const = default;
};
struct RemoveModel {
  std::size_t index = 0;
  DocumentModel model;
  bool operator==(const RemoveModel&) const = default;
};
}  // namespace step

using ModelStep = std::variant<step::InsertCurve, step::RemoveCurve, step::InsertHiddenCopy,
                               step::MoveCurve, step::SetVisible, step::JoinPart, step::LeavePart,
                               step::SetHeader, step::SetCoords, step::SetPartCoords, step::InsertExtreme,
                               step::RemoveExtreme, step::InsertModel, step::RemoveModel, step::SetTree,
                               step::SetGas, step::SetApprox>;
/// A journal of steps, applied in order.
using ModelSteps = std::vector<ModelStep>;

/// Applies one step; false (and nothing changed) if what it names is missing.
bool applyStep(std::vector<DocumentModel>& models, const ModelStep& s);
/// The exact inverse of applyStep.
bool revertStep(std::vector<DocumentModel>& models, const ModelStep& s);

/// Applies steps in order; on a failing step reverts the ones applied and returns false.
bool applySteps(std::vector<DocumentModel>& models, const std::vector<ModelStep>& steps);
/// Reverts steps in reverse order.
void revertSteps(std::vector<DocumentModel>& models, const std::vector<ModelStep>& steps);

/// Heap bytes a step holds (for the undo memory figures).
std::size_t stepBytes(const ModelStep& s);

/// Index of the model with this id, if any.
std::optional<std::size_t> modelIndex(const std::vector<DocumentModel>& models, const std::string& id);
/// Index of the curve with this id in an extreme's drawing order, if any.
std::optional<std::size_t> curveIndex(const Extreme& e, const std::string& curveId);

}  // namespace ink
