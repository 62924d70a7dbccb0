#pragma once
// A new extreme drawn for one bound part, at the coords its bone gives it in the camera view
// of an instance at a frame (the animator orients the bone, then draws the part as it now
// looks): a copy of the part's nearest extreme with partCoords {part: those coords}, the part's
// curves replaced by its in-between there drawn in place (its bone's rest head where the front
// has it), so the new extreme draws the frame as it was until the animator redraws it.
#include <string>

#include "core/commands/edit_plan.hpp"

namespace ink {

/// Coords closer than this on every channel are the same place.
inline constexpr double kSameCoords = 1e-9;

/// id = the new extreme's id. Refused for a missing instance or part, a part no bone carries,
/// or when the part already has an extreme at those coords.
EditPlan planCreatePartExtreme(const Document& doc, const std::string& instanceId, const std::string& partId,
                               double frame);

}  // namespace ink
