#pragma once
// The sorting order of one extreme: moving parts (as blocks) and curves in its drawing order,
// and showing or hiding a curve there. Moves are recorded as MoveCurve steps (no stroke copies).
#include "core/commands/edit_plan.hpp"

namespace ink {

/// Steps that take the extreme's drawing order to `order` (a permutation of its curve ids).
std::vector<ModelStep> reorderSteps(const DocumentModel& m, const Extreme& e, const std::vector<std::string>& order);

/// The part's curves, as one block in their present order, so its first lands at `position`.
StepsPlan planMovePart(const DocumentModel& m, const std::string& extremeId, const std::string& partId, std::size_t position);
/// One curve to `position` (clamped to the order).
StepsPlan planMoveCurve(const DocumentModel& m, const std::string& extremeId, const std::string& curveId, std::size_t position);
StepsPlan planSetVisible(const DocumentModel& m, const std::string& extremeId, const std::string& curveId, bool visible);

}  // namespace ink
