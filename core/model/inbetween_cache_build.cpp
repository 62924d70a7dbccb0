// Building an in-between cache: once per edit of the models, so compiled for size in wasm
// (cmake/wasm.cmake); inbetween_cache.cpp has the per-frame blending.
#include "core/model/inbetween_cache.hpp"

#include <cmath>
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

bool unit(const Rgba& c) {
  const auto in = [](float v) { return v >= 0 && v <= 1; };  // false for NaN
  return in(c.r) && in(c.g) && in(c.b) && in(c.a);
}

bool finite(const BrushStyle& b) {
  return std::isfinite(b.softness) && std::isfinite(b.spacing) && std::isfinite(b.flowRate) &&
         std::isfinite(b.jitter) && std::isfinite(b.tiltStretch);
}

// A weighted mean with weights >= 0 of equal floats is that float exactly (the double sums
// err by a few parts in 1e16, far below half a float's step), and clamping to 0..1 changes
// nothing in range: so a curve that looks the same in every extreme that shapes it can have
// its look copied instead of blended.
template <class Versions>
bool sameLook(const Versions& versions) {
  const StrokeStyle* a = nullptr;
  for (const auto& v : versions) {
    if (!v.shaped()) continue;
    const StrokeStyle& b = v.style;
    if (!a) {
      a = &b;
      if (!unit(b.color) || (b.fill && !unit(*b.fill)) || !finite(b.brush)) return false;
      continue;
    }
    const BrushStyle &x = a->brush, &y = b.brush;
    if (!(b.color == a->color) || !(b.fill == a->fill) || x.softness != y.softness || x.spacing != y.spacing ||
        x.flowRate != y.flowRate || x.jitter != y.jitter || x.tiltStretch != y.tiltStretch)
      return false;
  }
  return a != nullptr;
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
    curve.oneLook = sameLook(curve.versions);
    const Version& v0 = curve.versions.front();
    curve.first = v0.first, curve.count = v0.count;
    curve.uniform = curve.allShaped && extremes > 0;
    curve.alwaysSeen = extremes > 0;
    for (std::size_t e = 0; e < extremes; ++e) {
      const Version& v = curve.versions[e];
      curve.uniform = curve.uniform && v.present && v.count == v0.count && v.first == v0.first + e * v0.count;
      curve.alwaysSeen = curve.alwaysSeen && v.present && v.visible;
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
