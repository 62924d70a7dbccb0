#pragma once
// The sorting order of one extreme: moving parts (as blocks) and curves in its drawing order,
// and showing or hiding a curve there. Moves are recorded as MoveCurve steps (no stroke copies).
#include "core/model/ops/op_plan.hpp"

namespace ink {

/// Steps that take the extreme's drawing order to `order` (a permutation of its curve ids).
std::vector<ModelStep> reorderSteps(const Model& m, const Extreme& e, const std::vector<std::string>& order);

/// The part's curves, as one block in their present order, so its first lands at `position`.
OpPlan planMovePart(const Model& m, const std::string& extremeId, const std::string& partId, std::size_t position);
/// One curve to `position` (clamped to the order).
OpPlan planMoveCurve(const Model& m, const std::string& extremeId, const std::string& curveId, std::size_t position);
OpPlan planSetVisible(const Model& m, const std::string& extremeId, const std::string& curveId, bool visible);

}  // namespace ink
