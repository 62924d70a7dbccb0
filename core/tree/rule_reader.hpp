#pragma once
// Reading one production rule, `label : lc < pred > rc : cond -> succ : prob`
// (docs/trees.md, "Rules").
#include <vector>

#include "core/tree/expression_reader.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/rule_text_cursor.hpp"

namespace ink {

/// The rule on the cursor's line into `r`, or false with the cursor's error set. Its
/// expressions may use `constants`, `open` values and the parameters its left side names.
bool readRule(RuleTextCursor& c, const std::vector<NamedConstant>& constants, const std::vector<OpenValue>& open,
              Rule& r);

}  // namespace ink
