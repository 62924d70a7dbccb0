#include "core/tree/tree_drawing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/tree/tree_draw_order.hpp"
#include "core/tree/tree_wind.hpp"

namespace ink {

namespace {

// A child drawn from where its parent ends (no f between them) is joined to it.
bool attached(const Branch& b) {
  return glm::length(b.baseInParent) <= 1e-9 * std::max(1.0, b.length);
}

}  // namespace

void TreeDrawing::connect(const TreeSkeleton& tree) {
  const std::size_t n = tree.branches.size();
  childStart_.assign(n + 1, 0);
  children_.resize(n);
  const auto joins = [&](std::size_t i) {
    const Branch& b = tree.branches[i];
    return b.parent >= 0 && attached(b) && branches_[i].drawn && branches_[i].anatomy.hasSides() &&
           branches_[std::size_t(b.parent)].drawn && branches_[std::size_t(b.parent)].anatomy.hasSides();
  };
  for (std::size_t i = 0; i < n; ++i)
    if (joins(i)) ++childStart_[std::size_t(tree.branches[i].parent) + 1];
  for (std::size_t p = 0; p < n; ++p) childStart_[p + 1] += childStart_[p];
  for (std::size_t i = 0; i < n; ++i)
    if (joins(i)) children_[childStart_[std::size_t(tree.branches[i].parent)]++] = std::uint32_t(i);
  for (std::size_t p = n; p > 0; --p) childStart_[p] = childStart_[p - 1];
  childStart_[0] = 0;
  for (std::size_t p = 0; p < n; ++p) {
    if (childStart_[p] == childStart_[p + 1]) continue;
    joined_.clear();
    for (std::uint32_t k = childStart_[p]; k < childStart_[p + 1]; ++k) joined_.push_back(&branches_[children_[k]].sides);
    connectToParent(branches_[p].sides, joined_, jointFirmness(seen_[p], tree.branches[p].length));
  }
}

std::size_t TreeDrawing::drawInto(const TreeToDraw& tree, std::vector<std::size_t>& order, std::vector<Stroke>& out,
                                  std::size_t at) {
  if (out.size() < at) out.resize(at);
  if (!tree.skeleton || !tree.repository) {
    order.clear();
    return 0;
  }
  const TreeSkeleton& rest = *tree.skeleton;
  const TreeRepository& repository = *tree.repository;
  const std::size_t n = rest.branches.size();
  // Still air leaves the tree as it is: drawn from the rest skeleton, not a copy of it.
  const bool swaying = windBlows(tree.look.wind);
  if (swaying) swayTree(rest, tree.look.wind, tree.seed, tree.seconds, tree.placement.orientation, swayed_);
  const TreeSkeleton& shape = swaying ? swayed_ : rest;
  seeBranches(shape, tree.placement, tree.camera, seen_);
  previous_.swap(order);
  orderBranches(seen_, previous_, tree.hysteresis, order);

  const int oldest = rest.oldestAge();
  // w_age per age once a frame rather than two powers per branch (ageWidth clamps the age).
  ageWidths_.clear();
  if (oldest > 0 && oldest <= 65536)
    for (int age = 0; age <= oldest; ++age) ageWidths_.push_back(ageWidth(age, oldest, tree.widths));
  const auto widthAt = [&](int age) {
    return ageWidths_.empty() ? ageWidth(age, oldest, tree.widths) : ageWidths_[std::size_t(std::clamp(age, 0, oldest))];
  };
  const bool sticks = repository.branches.empty();
  const TreeAssignment* a = tree.assignment;
  const bool assigned = a && a->branchElement.size() == n && a->foliageElement.size() == n;
  branches_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Branch& b = shape.branches[i];
    const BranchInView& v = seen_[i];
    DrawnBranch& d = branches_[i];
    d.drawn = false;
    d.strokeCount = 0;
    d.foliageCount = 0;
    d.anatomy = {};
    if (!v.inFront || !(b.length > 0) || !std::isfinite(b.length)) continue;
    const BranchWidths w{widthAt(b.age) * v.scale, widthAt(b.age - 1) * v.scale};
    const std::uint32_t element = assigned ? a->branchElement[i] : 0;
    if (sticks || !assigned || element >= repository.branches.size()) {
      if (d.strokes.empty()) d.strokes.emplace_back();
      drawStick(v, w, d.strokes[0]);
      d.strokeCount = 1;
      d.drawn = std::isfinite(v.base.x + v.base.y + v.tip.x + v.tip.y) && w.lower >= 0 && std::isfinite(w.lower);
    } else {
      drawBranch(repository.branches[element], v, w, d, coords_);
    }
    const std::int32_t leaf = assigned ? a->foliageElement[i] : kNoFoliage;
    if (d.drawn && leaf >= 0 && std::size_t(leaf) < repository.foliage.size())
      drawFoliage(repository.foliage[std::size_t(leaf)], v, b.length, tree.foliageScale, d, coords_);
  }
  connect(shape);
  for (DrawnBranch& d : branches_) finishBranch(d);
  localFoliage(rest, tree.foliageOrder, group_);
  return emitter_.emit(branches_, order, group_, tree.look.detail, out, at);
}

}  // namespace ink
