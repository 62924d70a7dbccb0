#pragma once
// Reads an L-system's rule text (docs/trees.md, "Rules"). A mistake is refused with its line
// and column: the refusal's message starts "line 3, column 14: ", and `error` holds the same
// position for a panel to point at.
#include <optional>
#include <string_view>

#include "core/base/result.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/rule_text_cursor.hpp"

namespace ink {

/// Longest rule text read, characters (a hand-written system is a few hundred).
inline constexpr std::size_t kRuleTextLimit = 200'000;

struct LSystemReading {
  Result<LSystem> system;
  std::optional<RuleTextError> error;  // set exactly when `system` is refused
};

LSystemReading readLSystem(std::string_view text);

}  // namespace ink
