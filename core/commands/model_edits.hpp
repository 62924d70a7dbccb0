#pragma once
// Edits of whole models, which reach beyond one model (the sketch layer, the scene, the
// timeline): create, delete, remove a channel with its instance values and tracks.
#include <functional>
#include <string>

#include "core/commands/edit_plan.hpp"

namespace ink {

/// A new model with its first extreme at the default coords, holding the sketch-layer strokes
/// `fromSketch` (moved out of the sketch layer, in their drawing order) or empty. `doc` is a
/// copy the caller may mint ids from: the plan takes ids from doc.nextId on.
EditPlan planCreateModel(const Document& doc, std::string name, const std::vector<std::size_t>& fromSketch);
/// Removes the model, its instances and their tracks; the trees' assignments follow when it was
/// an element of the tree repository, and every phenomenon listing it as a component drops it.
EditPlan planDeleteModel(const Document& doc, const std::string& modelId);
/// Removes a custom channel (see planRemoveChannel), the instances' values of it and the
/// tracks animating it.
EditPlan planRemoveChannelEverywhere(const Document& doc, const std::string& modelId, const std::string& channelId);
/// Adds to `p` what a channel or bone leaving model `modelId` takes with it: `drop` applied to
/// each of its instances, and the tracks of those instances whose property `animates` names.
void dropFromInstances(const Document& doc, const std::string& modelId, PlannedEdit& p,
                       const std::function<void(Instance&)>& drop,
                       const std::function<bool(const std::string& property)>& animates);

}  // namespace ink
