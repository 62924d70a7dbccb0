#pragma once
// 6 -> 7 of the migration table (migrations.cpp), in a file of its own.
#include "core/base/result.hpp"
#include "core/doc/document.hpp"

namespace ink::io {

/// Format 7 gives point groups joint limits. A format-6 file has none: every group of the
/// sketch layer and of each model turns freely (limits off, the default range -180..180).
Result<> sixToSevenGroupLimits(Document& doc);

}  // namespace ink::io
