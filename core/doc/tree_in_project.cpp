#include "core/doc/tree_in_project.hpp"

#include <cmath>

#include "core/base/number_text.hpp"
#include "core/tree/grow.hpp"
#include "core/tree/tree_assignment.hpp"

namespace ink {

std::string outsideRange(double v, const TreeSettingRange& r) {
  if (!std::isfinite(v)) return std::string(r.what) + " must be a number";
  if (v >= r.lo && v <= r.hi) return {};
  return std::string(r.what) + " is " + numberText(r.lo) + " to " + numberText(r.hi) + ", not " + numberText(v);
}

RepositorySizes repositorySizes(const std::vector<DocumentModel>& models) {
  RepositorySizes n;
  for (const DocumentModel& m : models) {
    if (m.treeRole == TreeRole::Branch) ++n.branches;
    if (m.treeRole == TreeRole::Foliage) ++n.foliage;
  }
  return n;
}

std::vector<const DocumentModel*> repositoryOf(const std::vector<DocumentModel>& models, TreeRole role) {
  std::vector<const DocumentModel*> out;
  for (const DocumentModel& m : models)
    if (m.treeRole == role && role != TreeRole::None) out.push_back(&m);
  return out;
}

bool assignmentFits(const TreeSpec& spec, std::size_t branches, RepositorySizes sizes) {
  if (spec.assignedBranches != sizes.branches || spec.assignedFoliage != sizes.foliage) return false;
  // Without a branch drawing there is nothing to assign: the tree is drawn as sticks.
  const std::size_t expected = sizes.branches == 0 ? 0 : branches;
  return spec.assignment.branchElement.size() == expected && spec.assignment.foliageElement.size() == expected;
}

void assignAgain(TreeSpec& spec, const TreeSkeleton& skeleton, RepositorySizes sizes) {
  Result<TreeAssignment> a = assignElements(skeleton, sizes.branches, sizes.foliage, {spec.seed, spec.foliageOrder});
  spec.assignment = a ? std::move(a).value() : TreeAssignment{};
  spec.assignedBranches = sizes.branches;
  spec.assignedFoliage = sizes.foliage;
}

std::string_view toName(TreeRole role) {
  switch (role) {
    case TreeRole::Branch: return "branch";
    case TreeRole::Foliage: return "foliage";
    default: return "none";
  }
}

std::string_view toName(FoliageDetail detail) {
  switch (detail) {
    case FoliageDetail::GlobalOutline: return "global";
    case FoliageDetail::BranchOutlines: return "branches";
    default: return "every";
  }
}

std::string seedText(std::uint64_t seed) { return std::to_string(seed); }

Result<std::uint64_t> seedOfText(const std::string& text) {
  auto refused = [&] {
    return refuse("a seed is a whole number from 0 to 18446744073709551615, not \"" +
                  (text.size() > 40 ? text.substr(0, 37) + "..." : text) + "\"");
  };
  if (text.empty() || text.size() > 20) return refused();
  std::uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return refused();
    const std::uint64_t digit = std::uint64_t(c - '0');
    if (v > (UINT64_MAX - digit) / 10) return refused();
    v = v * 10 + digit;
  }
  return v;
}

}  // namespace ink
