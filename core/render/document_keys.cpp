#include "core/render/document_keys.hpp"

#include <algorithm>

#include "core/render/stroke_key.hpp"
#include "core/render/stroke_render.hpp"

namespace ink {

void DocumentKeys::compute(std::span<const Stroke* const> strokes, double toleranceScene) {
  const std::size_t n = strokes.size();
  keys_.resize(n);
  // Each stroke's path arrays lie apart in memory (between its samples): ask for the ones a few
  // strokes ahead while hashing this one, so the cache misses overlap instead of queueing.
  constexpr std::size_t kAhead = 6;
  auto prefetch = [&](std::size_t i) {
    if (!strokes[i]) return;
    const StrokePath& p = strokes[i]->path;
    for (const void* a : {static_cast<const void*>(p.points.data()), static_cast<const void*>(p.widths.data()),
                          static_cast<const void*>(p.alphas.data())})
      if (a) __builtin_prefetch(a);
  };
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) prefetch(i);
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetch(i + kAhead);
    keys_[i] = strokes[i] ? strokeRenderKey(*strokes[i]) : kNothingDrawn;
  }
  holes_.clear();
  closed_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (strokes[i] && takesPartInFills(*strokes[i])) closed_.push_back(std::uint32_t(i));
  if (closed_.size() < 2) return;
  closedBounds_.assign(closed_.size(), {});
  for (std::size_t c = 0; c < closed_.size(); ++c) {
    const auto& pts = strokes[closed_[c]]->path.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      closedBounds_[c].first.add(pts[k]);
      if (k % 3 == 0) closedBounds_[c].second.add(pts[k]);
    }
  }
  // Only closed strokes without a fill cut holes: a frame of foliage has thousands of fills and
  // few such strokes, so each fill looks at those alone.
  cutters_.clear();
  for (std::size_t d = 0; d < closed_.size(); ++d)
    if (!drawsFill(*strokes[closed_[d]])) cutters_.push_back(std::uint32_t(d));
  if (cutters_.empty()) return;
  for (std::size_t c = 0; c < closed_.size(); ++c) {
    const Stroke& outer = *strokes[closed_[c]];
    if (!drawsFill(outer)) continue;
    bool ringMade = false;
    for (std::uint32_t d : cutters_) {
      if (!closedBounds_[c].first.contains(closedBounds_[d].second)) continue;
      if (!ringMade) {
        centreRing(outer, toleranceScene, ring_, flat_);
        ringMade = true;
      }
      const Stroke& inner = *strokes[closed_[d]];
      if (liesInside(inner, ring_)) {
        holes_.push_back({closed_[c], &inner});
        keys_[closed_[c]] = mixKey(keys_[closed_[c]], strokeRenderKey(inner));
      }
    }
  }
}

void DocumentKeys::holesOf(std::size_t i, std::vector<const Stroke*>& out) const {
  out.clear();
  auto it = std::lower_bound(holes_.begin(), holes_.end(), std::uint32_t(i),
                             [](const auto& h, std::uint32_t s) { return h.first < s; });
  for (; it != holes_.end() && it->first == i; ++it) out.push_back(it->second);
}

}  // namespace ink
