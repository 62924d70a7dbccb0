#pragma once
// Format 6 -> 7, the motion paths' part (kept apart so another part of the same step can join
// it): format 7 gives the timeline drawn arcs of motion (Timeline::motionPaths). A format-6
// file has none, so its instances move between their keys in straight lines as they did.
#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/io/format_fields.hpp"

namespace ink::io {

inline FieldSet motionPathFields() { return {FormatField::MotionPaths}; }
/// The fill: no paths (a format-6 document read fresh has none; said explicitly).
Result<> sixToSevenMotionPaths(Document& doc);

}  // namespace ink::io
