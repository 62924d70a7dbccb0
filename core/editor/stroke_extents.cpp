#include "core/editor/stroke_extents.hpp"

#include <algorithm>

#include "core/editor/stroke_geometry.hpp"

namespace ink {

StrokeExtent extentOf(const Stroke& s) {
  StrokeExtent x;
  x.maxWidth = maxWidth(s.path);
  for (Vec2 p : s.path.points) x.box.add(p);
  x.box = x.box.grown(0.5 * x.maxWidth);
  return x;
}

const std::vector<StrokeExtent>& StrokeExtents::of(const std::vector<Stroke>& strokes,
                                                   std::uint64_t revision, const DrawingRef& target) {
  if (validFor(revision, target) && drawing_ == &strokes && extents_.size() == strokes.size())
    return extents_;
  extents_.clear();
  extents_.reserve(strokes.size() + strokes.size() / 4 + 16);  // room to follow new strokes
  for (const Stroke& s : strokes) extents_.push_back(extentOf(s));
  revision_ = revision;
  target_ = target;
  drawing_ = &strokes;
  return extents_;
}

bool StrokeExtents::validFor(std::uint64_t revision, const DrawingRef& target) const {
  return revision_ != 0 && revision_ == revision && target_ == target;
}

void StrokeExtents::replaced(const std::vector<Stroke>& strokes, std::size_t index, std::size_t count) {
  if (revision_ == 0 || index >= extents_.size() || index + count > strokes.size()) return clear();
  // One shift of the extents above (a big drawing has thousands), not an erase and an insert.
  auto at = extents_.begin() + std::ptrdiff_t(index);
  if (count == 0) {
    extents_.erase(at);
    return;
  }
  if (count > 1) at = extents_.insert(at + 1, count - 1, StrokeExtent{}) - 1;
  for (std::size_t k = 0; k < count; ++k) at[std::ptrdiff_t(k)] = extentOf(strokes[index + k]);
}

void StrokeExtents::applied(const Edit& e, bool reverted) {
  if (revision_ == 0) return;
  if (!(e.target == target_) || !(target_.isSketch() || (e.modelSteps.empty() && e.stepsBefore.empty())))
    return clear();
  const auto& out = reverted ? e.added : e.removed;
  const auto& in = reverted ? e.removed : e.added;
  // The same steps, in the same order, as applyEdit / revertEdit take on the strokes.
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    if (it->index >= extents_.size()) return clear();
    extents_.erase(extents_.begin() + std::ptrdiff_t(it->index));
  }
  for (const auto& item : in) {
    if (item.index > extents_.size()) return clear();
    extents_.insert(extents_.begin() + std::ptrdiff_t(item.index), extentOf(item.stroke));
  }
}

void StrokeExtents::advance(const DrawingRef& target, std::uint64_t from, std::uint64_t to) {
  if (validFor(from, target)) revision_ = to;
}

void StrokeExtents::clear() {
  extents_.clear();
  revision_ = 0;
  drawing_ = nullptr;
}

}  // namespace ink
