#pragma once
// Parts of a model: add, rename, delete (its curves become part-less), assign curves.
#include "core/commands/op_plan.hpp"

namespace ink {

OpPlan planAddPart(const DocumentModel& m, std::string id, std::string name);
OpPlan planRenamePart(const DocumentModel& m, const std::string& partId, std::string name);
OpPlan planDeletePart(const DocumentModel& m, const std::string& partId);
/// Moves `curveIds` out of whatever part they are in and into `partId` ("" = none).
OpPlan planAssignToPart(const DocumentModel& m, const std::vector<std::string>& curveIds, const std::string& partId);

}  // namespace ink
