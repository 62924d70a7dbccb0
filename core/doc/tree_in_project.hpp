#pragma once
// A tree as the project holds it (docs/trees.md, "In the project"): the ranges of a tree model's
// settings (what the file and the edits accept), growing its skeleton from its spec, the
// repository's sizes (every model with a tree role, in the model order) and keeping the saved
// assignment of the repository's drawings current.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.hpp"
#include "core/doc/document_model.hpp"
#include "core/tree/branch.hpp"
#include "core/tree/derivation.hpp"
#include "core/tree/tree_growth.hpp"  // growTree: the skeleton a spec grows

namespace ink {

/// An accepted range of a tree setting, with its name for messages.
struct TreeSettingRange {
  double lo, hi;
  const char* what;
};
inline constexpr TreeSettingRange kTreeDepthRange{-1, 100, "the depth (-1: the rules' own)"};
inline constexpr TreeSettingRange kFoliageOrderRange{0, 1000, "the foliage level"};
inline constexpr TreeSettingRange kTreeWidthRange{0, 10'000, "a width (tree px)"};
inline constexpr TreeSettingRange kWidthExponentRange{0.1, 10, "the width exponent"};
inline constexpr TreeSettingRange kFoliageScaleRange{0.01, 100, "the foliage size (branch lengths)"};
inline constexpr TreeSettingRange kOpenValueRange{-1e9, 1e9, "an open value"};
/// The longest saved assignment: one per branch of the largest tree the module limit lets grow.
inline constexpr std::size_t kMaxAssignedBranches = kDefaultModuleLimit;
/// The most repository elements of one kind an assignment may claim (the file's model limit).
inline constexpr std::uint32_t kMaxRepositoryElements = 1000;

/// "" when `v` is a number inside `r`, else the refusal ("the depth (...) is -1 to 100, not 300").
std::string outsideRange(double v, const TreeSettingRange& r);

/// How many branch and foliage models the project's repository holds.
struct RepositorySizes {
  std::uint32_t branches = 0, foliage = 0;
  bool operator==(const RepositorySizes&) const = default;
};
RepositorySizes repositorySizes(const std::vector<DocumentModel>& models);
/// The repository's models of one role, in the model order (what the assignment indexes).
std::vector<const DocumentModel*> repositoryOf(const std::vector<DocumentModel>& models, TreeRole role);

/// Whether the saved assignment fits a skeleton of `branches` branches and the repository as it
/// is (design: otherwise it is made again from the seed).
bool assignmentFits(const TreeSpec& spec, std::size_t branches, RepositorySizes sizes);
/// Makes the assignment again for `skeleton` and the repository's sizes (empty when the
/// repository has no branch drawing: the tree is drawn as sticks).
void assignAgain(TreeSpec& spec, const TreeSkeleton& skeleton, RepositorySizes sizes);

/// The names the file and the page use: "none", "branch", "foliage"; "global", "branches", "every".
std::string_view toName(TreeRole role);
std::string_view toName(FoliageDetail detail);

/// A seed as the file and the page write it: its decimal digits (64 bits do not fit a JS number).
std::string seedText(std::uint64_t seed);
/// The seed a decimal text stands for: digits only, below 2^64; else why not.
Result<std::uint64_t> seedOfText(const std::string& text);

}  // namespace ink
