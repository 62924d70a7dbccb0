#include "core/rig/skeleton_checks.hpp"

// Placeholder so everything links; the checks are being written.
namespace ink {

std::optional<std::string> checkSkeleton(const Skeleton&, const SkeletonContext&) { return std::nullopt; }

bool sortParentsFirst(std::vector<Bone>&) { return true; }

}  // namespace ink
