#pragma once
// From rule text to a tree's skeleton in one call: read, derive, interpret.
#include <string_view>

#include "core/base/result.hpp"
#include "core/tree/branch.hpp"
#include "core/tree/derivation.hpp"
#include "core/tree/lsystem.hpp"

namespace ink {

/// The skeleton the system grows with `options` (seed, depth, open values, module limit).
Result<TreeSkeleton> growSkeleton(const LSystem& system, const DeriveOptions& options = {});
/// The same from rule text; a mistake in it is refused with its line and column.
Result<TreeSkeleton> growSkeleton(std::string_view ruleText, const DeriveOptions& options = {});

}  // namespace ink
