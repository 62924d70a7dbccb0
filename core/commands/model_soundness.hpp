#pragma once
// Whether an edit leaves every model it changes as a saved file must hold it: a sound skeleton
// (bindings, overrides naming what the model has) and sound extremes drawn for parts (each part
// bound, one value per channel, no part with two extremes at coordinates the file cannot tell
// apart), and sound facial emotion channels, emotion groups and generated marks (core/face's
// emotion_checks.hpp). The model operations predate skeletons, so the Editor asks this of each plan before
// committing it, and refuses with what to do first.
#include <optional>
#include <string>

#include "core/doc/edit.hpp"

namespace ink {

/// nullopt when the models `edit` produces are sound; else a message naming what stands in
/// the way ("Part 'Arm' is bound to bone 'upper arm': unbind it first").
std::optional<std::string> modelsStaySound(const Document& doc, const Edit& edit);

/// The same rules for one model; `before` (may be null) names what the edit took away.
std::optional<std::string> modelProblem(const DocumentModel* before, const DocumentModel& after);

}  // namespace ink
