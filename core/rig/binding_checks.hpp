#pragma once
// The parts of checkSkeleton about what the bones carry and the order overrides (the bones
// themselves are checked first, so these may look bones up by id).
#include <optional>
#include <string>

#include "core/rig/skeleton_checks.hpp"

namespace ink {

/// Bindings: one of part / curve, both known and bound once, a known bone, a second bone
/// that is its parent or child, sound weights.
std::optional<std::string> checkBindings(const Skeleton& skeleton, const SkeletonContext& context);

/// Overrides: a unique id, known extreme / parts / channel, a finite range.
std::optional<std::string> checkOverrides(const Skeleton& skeleton, const SkeletonContext& context);

}  // namespace ink
