#include "core/tree/tree_assignment.hpp"

#include "core/tree/tree_random.hpp"

namespace ink {

namespace {
// Two streams per seed, one per kind of element, so adding foliage to the repository never
// changes which branch element a branch has.
constexpr std::uint64_t kBranchStream = 0x42524E43484553ull, kFoliageStream = 0x464F4C49414745ull;
}  // namespace

Result<TreeAssignment> assignElements(const TreeSkeleton& tree, std::size_t branchElements,
                                      std::size_t foliageElements, const AssignmentSettings& settings) {
  if (branchElements == 0) return refuse("the repository has no branch to draw the tree with: draw one first");
  if (branchElements > 0xFFFFFFFFu || foliageElements > 0x7FFFFFFFu) return refuse("the repository is too large");
  TreeAssignment a;
  a.branchElement.reserve(tree.branches.size());
  a.foliageElement.reserve(tree.branches.size());
  for (std::size_t i = 0; i < tree.branches.size(); ++i) {
    a.branchElement.push_back(randomAt(settings.seed ^ kBranchStream, i).below(std::uint32_t(branchElements)));
    const bool leafy = foliageElements > 0 && tree.branches[i].order >= settings.foliageOrder;
    a.foliageElement.push_back(
        leafy ? std::int32_t(randomAt(settings.seed ^ kFoliageStream, i).below(std::uint32_t(foliageElements)))
              : kNoFoliage);
  }
  return a;
}

}  // namespace ink
