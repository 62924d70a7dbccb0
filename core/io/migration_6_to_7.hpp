#pragma once
// 6 -> 7 of the migration table (migrations.cpp), in a file of its own: two parts, the groups'
// joint limits (here) and the drawn arcs of motion (migration_motion_paths.hpp).
#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/io/migration_motion_paths.hpp"

namespace ink::io {

/// Format 7 gives point groups joint limits. A format-6 file has none: every group of the
/// sketch layer and of each model turns freely (limits off, the default range -180..180).
Result<> sixToSevenGroupLimits(Document& doc);

/// The whole step: both parts.
Result<> sixToSeven(Document& doc);

}  // namespace ink::io
