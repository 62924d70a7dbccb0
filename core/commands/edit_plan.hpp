#pragma once
// A planned command: the Edit to commit and the id of what it creates, or why it was refused
// (nothing changes then). Model operations plan their model steps alone (StepsPlan), which
// fromSteps makes an edit of the document.
#include <string>

#include "core/base/result.hpp"
#include "core/doc/edit.hpp"

namespace ink {

struct PlannedEdit {
  Edit edit;
  std::string id;  // what it created, if anything
};

using EditPlan = Result<PlannedEdit>;
using StepsPlan = Result<ModelSteps>;

/// Planned model steps as an edit of `doc` labelled `label`; a refusal as it was.
EditPlan fromSteps(const Document& doc, StepsPlan steps, std::string label);

}  // namespace ink
