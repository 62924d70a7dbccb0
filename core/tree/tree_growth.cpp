#include "core/tree/tree_growth.hpp"

#include <algorithm>

#include "core/tree/grow.hpp"

namespace ink {

bool sameGrowth(const TreeSpec& a, const TreeSpec& b) {
  return a.rules == b.rules && a.seed == b.seed && a.depth == b.depth && a.open == b.open;
}

Result<TreeSkeleton> growTree(const TreeSpec& spec) {
  DeriveOptions options;
  options.seed = spec.seed;
  if (spec.depth >= 0) options.depth = spec.depth;
  for (const auto& [name, value] : spec.open) options.open.push_back({name, value});
  return growSkeleton(spec.rules, options);
}

TreeAssignment currentAssignment(const TreeSpec& spec, const TreeSkeleton& skeleton, std::size_t branches,
                                 std::size_t foliage) {
  const std::size_t n = skeleton.branches.size();
  const TreeAssignment& saved = spec.assignment;
  const bool fits = saved.branchElement.size() == n && saved.foliageElement.size() == n &&
                    spec.assignedBranches == branches && spec.assignedFoliage == foliage && branches > 0 &&
                    std::all_of(saved.branchElement.begin(), saved.branchElement.end(),
                                [&](std::uint32_t e) { return e < branches; }) &&
                    std::all_of(saved.foliageElement.begin(), saved.foliageElement.end(),
                                [&](std::int32_t f) { return f == kNoFoliage || (f >= 0 && std::size_t(f) < foliage); });
  if (fits) return saved;
  auto made = assignElements(skeleton, std::max<std::size_t>(branches, 1), foliage, {spec.seed, spec.foliageOrder});
  return made ? made.value() : TreeAssignment{};
}

}  // namespace ink
