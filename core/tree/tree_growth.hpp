#pragma once
// A tree model's skeleton and assignment from its spec (core/tree/tree_spec.hpp): what the
// frame evaluation grows once per change of the rules, seed, depth or open values, and the
// assignment it draws with.
#include <cstddef>

#include "core/base/result.hpp"
#include "core/tree/branch.hpp"
#include "core/tree/tree_assignment.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

/// What a grown skeleton depends on: two specs equal here grow the same tree.
bool sameGrowth(const TreeSpec& a, const TreeSpec& b);

/// The skeleton of the spec's rules with its seed, depth (-1: the rules' own) and open values,
/// within the default module limit; or why not.
Result<TreeSkeleton> growTree(const TreeSpec& spec);

/// The assignment to draw `skeleton` with from a repository of `branches` and `foliage`
/// elements: the spec's saved one while it was made for this skeleton's branch count and these
/// sizes, else made again from the seed and foliage order (a loaded file that disagrees). With
/// no branch element the branches are sticks, but foliage is still assigned.
TreeAssignment currentAssignment(const TreeSpec& spec, const TreeSkeleton& skeleton, std::size_t branches,
                                 std::size_t foliage);

}  // namespace ink
