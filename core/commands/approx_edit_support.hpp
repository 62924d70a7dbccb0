#pragma once
// What the approx edits share (approx_edits.cpp, approx_paint_edits.cpp,
// approx_silhouette_edits.cpp): finding the model and object, and turning a checked spec into
// the edit's SetApprox step.
#include <optional>
#include <string>

#include "core/commands/approx_edits.hpp"

namespace ink::approx_edit {

/// The model, refused when missing or a tree or phenomenon (they hold no objects).
Result<const DocumentModel*> modelFor(const Document& doc, const std::string& modelId);
/// The model with objects, refused when it has none.
Result<const DocumentModel*> modelWithObjects(const Document& doc, const std::string& modelId);
std::optional<std::size_t> objectIndex(const ApproxSpec& spec, const std::string& objectId);
/// `after` checked against the model as `steps` leave it; refused with the path of the first
/// problem, else the steps with the SetApprox step appended.
Result<ModelSteps> withSpec(const DocumentModel& m, ModelSteps steps, ApproxSpec after);
/// withSpec as an edit of `doc` labelled `label`.
EditPlan specEdit(const Document& doc, const DocumentModel& m, ApproxSpec after, std::string label,
                  ModelSteps steps = {});

}  // namespace ink::approx_edit
