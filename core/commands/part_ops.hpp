#pragma once
// Parts of a model: add, rename, delete (its curves become part-less), assign curves.
#include "core/commands/edit_plan.hpp"

namespace ink {

StepsPlan planAddPart(const DocumentModel& m, std::string id, std::string name);
StepsPlan planRenamePart(const DocumentModel& m, const std::string& partId, std::string name);
StepsPlan planDeletePart(const DocumentModel& m, const std::string& partId);
/// Moves `curveIds` out of whatever part they are in and into `partId` ("" = none).
StepsPlan planAssignToPart(const DocumentModel& m, const std::vector<std::string>& curveIds, const std::string& partId);

}  // namespace ink
