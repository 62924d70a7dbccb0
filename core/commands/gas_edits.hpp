#pragma once
// The edits of the project's gaseous phenomena (docs/gas.md, "In the studio"): a new phenomenon
// (a model whose extremes hold its animation path, and an instance in the camera's field), its
// spec checked by the one rule set (core/gas/gas_checks.hpp), the curves of one of its path
// parts cleared for drawing again, and the component lists kept when a listed model goes. Each
// is one undo step.
#include <string>

#include "core/commands/edit_plan.hpp"
#include "core/gas/gas_checks.hpp"

namespace ink {

/// The names of a new phenomenon's parts and its age channel.
inline constexpr const char* kBoundaryAName = "Boundary A";
inline constexpr const char* kBoundaryBName = "Boundary B";
inline constexpr const char* kAccelerationName = "Acceleration";
inline constexpr const char* kAgeChannelId = "age";

/// A phenomenon model "Phenomenon N": parts Boundary A, Boundary B and Acceleration named in its
/// spec, the channel "age" (0..100, 0 at rest) beside yaw and pitch, one extreme at rest with
/// the parts empty for the animator to draw in, and an instance of it at the middle of the
/// camera's field, at the depth where it is drawn at its own size. The plan's id is the model's.
EditPlan planNewPhenomenon(const Document& doc);

/// The phenomenon's spec replaced by `after` (isGas kept): refused, with the field's path, when a
/// number is out of its range or a part or component id names nothing it may.
EditPlan planSetGasSpec(const Document& doc, const std::string& modelId, GasSpec after);

/// Every curve of the phenomenon's part `partId` taken out of every extreme, so the animator
/// can draw it again; refused when the part is empty or not one of the spec's three.
EditPlan planClearGasPart(const Document& doc, const std::string& modelId, const std::string& partId);

/// What a phenomenon's spec is to check against: its parts and the project's models.
std::optional<GasProblem> checkGasInProject(const Document& doc, const DocumentModel& phenomenon, const GasSpec& spec);

/// After `p`'s model steps: every phenomenon listing a model that is gone (or no longer an
/// ordinary model), or naming a part it no longer has, loses it from its spec, as steps
/// appended to `p` (deleting a component cleans the lists in the same undo step).
void keepGasReferences(const Document& doc, PlannedEdit& p);

}  // namespace ink
