#pragma once
// A file of an older format version becomes a JSON tree for its migration steps. Before that,
// its text is checked with the streaming cursor, so hostile nesting never reaches the tree
// builder and the problems a tree would hide are still reported with their path: malformed
// text, numbers too large for a double (a tree would turn 1e999 into null) and a field that
// appears twice in one object (a tree would keep one copy silently).
#include <string>
#include <string_view>

namespace ink::io {

/// "" when the text is one well-formed JSON value, else "<path>: <problem>", e.g.
/// "strokes[1].style.fill[2]: 1e999 is not a finite number".
std::string checkOldFileText(std::string_view text, int maxDepth);

}  // namespace ink::io
