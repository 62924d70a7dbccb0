#pragma once
// Which of the animator's drawings each 3D branch is drawn with (dissertation 8.4.1, Listing
// 8.1's pre-process): every branch gets one of the repository's branch elements and, at or
// beyond the foliage order, one of its foliage elements. Seeded and kept, so every frame draws
// a branch with the same drawings: that is what keeps the tree coherent from frame to frame.
#include <cstdint>
#include <vector>

#include "core/base/result.hpp"
#include "core/tree/branch.hpp"

namespace ink {

/// No foliage element on the branch.
inline constexpr std::int32_t kNoFoliage = -1;

struct TreeAssignment {
  std::vector<std::uint32_t> branchElement;  // per 3D branch: index into the repository's branches
  std::vector<std::int32_t> foliageElement;  // per 3D branch: index into its foliage, or kNoFoliage
  bool operator==(const TreeAssignment&) const = default;
};

struct AssignmentSettings {
  std::uint64_t seed = 0;
  /// The lowest order that carries foliage (the dissertation's FOLIAGE level): 0 puts foliage on
  /// every branch, 2 on the laterals of laterals and beyond.
  int foliageOrder = 2;
  bool operator==(const AssignmentSettings&) const = default;
};

/// Draws the assignment. Each branch's picks depend only on the seed and the branch's index, so
/// a tree that grows more branches keeps the drawings of those it had. Refused without a branch
/// element to draw with; without foliage elements the tree is bare.
Result<TreeAssignment> assignElements(const TreeSkeleton& tree, std::size_t branchElements,
                                      std::size_t foliageElements, const AssignmentSettings& settings);

}  // namespace ink
