// Building an in-between cache: once per edit of the models, so compiled for size in wasm
// (cmake/wasm.cmake); inbetween_cache.cpp has the per-frame blending.
#include "core/model/inbetween_cache.hpp"

#include <unordered_map>

#include "core/model/common_segments.hpp"
#include "core/model/curve_overlap.hpp"

namespace ink {

namespace {

// Extremes drawn for bound parts only (level 2) are not drawings of the whole model: whole-model
// in-betweening leaves them out, unless the model has no other extremes at all.
bool hasPartExtremesToSkip(const Model& model) {
  bool part = false, whole = false;
  for (const Extreme& e : model.extremes) (e.partCoords.empty() ? whole : part) = true;
  return part && whole;
}

}  // namespace

void InbetweenCache::build(const Model& model) {
  if (hasPartExtremesToSkip(model)) {
    Model whole = model;
    std::erase_if(whole.extremes, [](const Extreme& e) { return !e.partCoords.empty(); });
    return build(whole);
  }
  surroundings_.build(model);
  smooth_ = model.blend == BlendMode::Smooth;
  curves_.clear();
  points_.clear();
  widths_.clear();
  alphas_.clear();
  order_.assign(model.extremes.size(), {});
  std::size_t extremes = model.extremes.size();
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::vector<const StrokePath*>> paths;  // per curve, per extreme
  for (std::size_t e = 0; e < extremes; ++e) {
    for (const Stroke& s : model.extremes[e].curves) {
      auto [it, added] = index.try_emplace(s.id, curves_.size());
      if (added) {
        curves_.push_back({s.id, std::vector<Version>(extremes)});
        paths.emplace_back(extremes, nullptr);
      }
      Version& v = curves_[it->second].versions[e];
      if (v.present) continue;  // a duplicate id in one extreme: the first counts
      v = {true, s.visible, s.closed, s.device, s.fit, s.style, 0, 0, s.flow, s.lean};
      paths[it->second][e] = &s.path;
      order_[e].push_back(it->second);
    }
  }
  // Curves missing from an extreme (an invalid model) go on top, in order of appearance.
  for (std::size_t e = 0; e < extremes; ++e)
    for (std::size_t c = 0; c < curves_.size(); ++c)
      if (!curves_[c].versions[e].present) order_[e].push_back(c);
  // A curve's versions side by side: blending one curve reads one small stretch of memory.
  for (std::size_t c = 0; c < curves_.size(); ++c) {
    Curve& curve = curves_[c];
    std::vector<StrokePath> common = commonSegments(paths[c]);
    curve.allShaped = true;
    for (std::size_t e = 0; e < extremes; ++e) {
      Version& v = curve.versions[e];
      const StrokePath& p = common[e];
      v.first = std::uint32_t(points_.size());
      v.count = v.present ? std::uint32_t(p.points.size()) : 0;
      if (v.count == 0) {
        curve.allShaped = false;
        continue;
      }
      points_.insert(points_.end(), p.points.begin(), p.points.end());
      widths_.insert(widths_.end(), p.widths.begin(), p.widths.end());
      alphas_.insert(alphas_.end(), p.alphas.begin(), p.alphas.end());
    }
  }
  buildOrderFacts(paths);
}

// Where each curve is in each extreme's order, and which pairs overlap where both are seen
// (for curves hidden somewhere: the in-between's order of the others is the nearest's).
void InbetweenCache::buildOrderFacts(const std::vector<std::vector<const StrokePath*>>& paths) {
  const std::size_t n = curves_.size(), extremes = order_.size();
  place_.assign(extremes, std::vector<std::uint32_t>(n, 0));
  for (std::size_t e = 0; e < extremes; ++e)
    for (std::size_t i = 0; i < order_[e].size(); ++i) place_[e][order_[e][i]] = std::uint32_t(i);
  orders_.clear();
  seen_.assign(extremes, std::vector<char>(n, 0));
  for (std::size_t e = 0; e < extremes; ++e)
    for (std::size_t c = 0; c < n; ++c) seen_[e][c] = curves_[c].versions[e].present && curves_[c].versions[e].visible;
  hiddenRow_.assign(n, kNoOverlapRow);
  std::uint32_t rows = 0;
  for (std::size_t c = 0; c < n; ++c)
    for (const Version& v : curves_[c].versions)
      if (!(v.present && v.visible)) {
        hiddenRow_[c] = rows++;
        break;
      }
  overlaps_.assign(extremes, {});
  if (rows == 0) return;
  for (std::size_t e = 0; e < extremes; ++e) {
    std::vector<CurveOutline> outlines(n);
    auto shown = [&](std::size_t c) { return curves_[c].versions[e].present && curves_[c].versions[e].visible && paths[c][e]; };
    for (std::size_t c = 0; c < n; ++c) {
      const Version& v = curves_[c].versions[e];
      if (shown(c)) outlines[c] = curveOutline(*paths[c][e], v.closed && v.style.fill.has_value());
    }
    std::vector<char>& bits = overlaps_[e];
    bits.assign(std::size_t(rows) * n, 0);
    for (std::size_t a = 0; a < n; ++a) {
      if (hiddenRow_[a] == kNoOverlapRow || !shown(a)) continue;
      for (std::size_t b = 0; b < n; ++b)
        if (b != a && shown(b) && curvesOverlap(outlines[a], outlines[b])) bits[std::size_t(hiddenRow_[a]) * n + b] = 1;
    }
  }
}

}  // namespace ink
