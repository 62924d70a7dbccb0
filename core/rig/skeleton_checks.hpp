#pragma once
// Whether a skeleton is sound for its model: the checks the file reader and the edits share.
// Each failure is a message an animator can act on, naming the bone, binding or override.
#include <optional>
#include <string>
#include <vector>

#include "core/rig/bone.hpp"

namespace ink {

/// The ids the skeleton may refer to.
struct SkeletonContext {
  std::vector<std::string> partIds, curveIds, extremeIds, channelIds;
};

/// nullopt when sound; else the first problem: a duplicate or empty bone id, a parent that is
/// missing, a cycle in the hierarchy ("bone b3 is its own ancestor"), a parent after its child,
/// a non-finite head or length <= 0, a rest rotation that is not a finite unit quaternion,
/// limits with min > max or non-finite; a binding to a missing bone, part or curve, with both
/// or neither of part/curve, two bindings of one part or curve, a second bone that is not the
/// parent or a child of the bone, weights negative, not summing to 1 (within 1e-6), non-finite,
/// not ascending, or given without a second bone; an override naming a missing extreme, part or
/// channel, or with a non-finite range.
std::optional<std::string> checkSkeleton(const Skeleton& skeleton, const SkeletonContext& context);

/// Puts the bones in parents-first order (stable otherwise). False (bones untouched) on a
/// missing parent or a cycle.
bool sortParentsFirst(std::vector<Bone>& bones);

}  // namespace ink
