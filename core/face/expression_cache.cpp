#include "core/face/expression_cache.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/face/emotion_channels.hpp"

namespace ink {

namespace {

/// The model restricted to `channels` (indices, in model order), the whole-model extremes that
/// `keep` accepts (their coords restricted alike) and, when `curves` is not null, those curves.
template <class Keep>
Model subModel(const Model& m, const std::vector<std::size_t>& channels, Keep keep,
               const std::unordered_set<std::string>* curves, std::vector<std::size_t>* extremes) {
  Model sub;
  sub.id = m.id;
  sub.blend = m.blend;
  for (std::size_t c : channels) sub.channels.push_back(m.channels[c]);
  for (std::size_t k = 0; k < m.extremes.size(); ++k) {
    const Extreme& e = m.extremes[k];
    if (!e.partCoords.empty() || !keep(e)) continue;  // level 2's part extremes are the rig's
    Extreme x;
    x.id = e.id;
    for (std::size_t c : channels) x.coords.push_back(c < e.coords.size() ? e.coords[c] : m.channels[c].defaultValue);
    if (curves) {
      for (const Stroke& s : e.curves)
        if (curves->count(s.id)) x.curves.push_back(s);
    } else {
      x.curves = e.curves;
    }
    sub.extremes.push_back(std::move(x));
    if (extremes) extremes->push_back(k);
  }
  return sub;
}

/// A model of channels and extreme places only, for Surroundings: the sub-model's extremes
/// whose `fixed` coords are all neutral, restricted to `keep` channels.
Model placesOf(const Model& sub, const std::vector<std::size_t>& keep, const std::vector<std::size_t>& fixed,
               std::vector<std::size_t>& extremes) {
  Model places;
  for (std::size_t c : keep) places.channels.push_back(sub.channels[c]);
  for (std::size_t k = 0; k < sub.extremes.size(); ++k) {
    const Extreme& e = sub.extremes[k];
    if (std::any_of(fixed.begin(), fixed.end(), [&](std::size_t c) { return e.coords[c] != kNeutralDegree; })) continue;
    Extreme x;
    x.id = e.id;
    for (std::size_t c : keep) x.coords.push_back(e.coords[c]);
    places.extremes.push_back(std::move(x));
    extremes.push_back(k);
  }
  return places;
}

}  // namespace

void ExpressionCache::build(const Model& model) {
  parts_.clear();
  curvePart_.clear();
  baseChannels_.clear();
  baseExtremes_.clear();
  const std::vector<std::string> faces = partsWithEmotions(model);
  if (faces.empty()) return base_.build(model);

  for (std::size_t c = 0; c < model.channels.size(); ++c)
    if (!model.channels[c].emotion()) baseChannels_.push_back(c);
  base_.build(subModel(model, baseChannels_, [&](const Extreme& e) { return extremeShowsPart(model, e, ""); },
                       nullptr, &baseExtremes_));
  for (const std::string& partId : faces) {
    const Part* part = nullptr;
    for (const Part& p : model.parts)
      if (p.id == partId) part = &p;
    if (!part) continue;
    PartBlend blend;
    const std::vector<std::size_t> own = emotionChannelsOf(model, partId);
    for (std::size_t c = 0; c < model.channels.size(); ++c) {
      const bool mine = std::find(own.begin(), own.end(), c) != own.end();
      if (!model.channels[c].emotion() || mine) {
        if (mine) blend.emotions.push_back(blend.channels.size());
        blend.channels.push_back(c);
      }
    }
    const std::unordered_set<std::string> curves(part->curveIds.begin(), part->curveIds.end());
    const Model sub = subModel(model, blend.channels, [&](const Extreme& e) { return extremeShowsPart(model, e, partId); },
                               &curves, nullptr);
    blend.cache.build(sub);
    // The axes: the model-wide channels with none of the part's emotions, or with one of them.
    std::vector<std::size_t> wide;
    for (std::size_t k = 0; k < blend.channels.size(); ++k)
      if (std::find(blend.emotions.begin(), blend.emotions.end(), k) == blend.emotions.end()) wide.push_back(k);
    auto axis = [&](std::size_t emotion) {
      Axis a;
      a.channels = wide;
      std::vector<std::size_t> fixed;
      for (std::size_t e : blend.emotions) (e == emotion ? a.channels : fixed).push_back(e);
      std::sort(a.channels.begin(), a.channels.end());
      a.surroundings.build(placesOf(sub, a.channels, fixed, a.extremes));
      return a;
    };
    blend.neutral = axis(std::size_t(-1));
    for (std::size_t e : blend.emotions) blend.axes.push_back(axis(e));
    for (const std::string& id : part->curveIds) curvePart_.emplace(id, std::uint32_t(parts_.size()));
    parts_.push_back(std::move(blend));
  }
}

void ExpressionCache::project(const std::vector<double>& coords, const std::vector<std::size_t>& channels,
                              std::vector<double>& out) const {
  out.resize(channels.size());
  // A missing value is the channel's default: NaN says so to the sub-model's cache.
  for (std::size_t k = 0; k < channels.size(); ++k)
    out[k] = channels[k] < coords.size() ? coords[channels[k]] : std::nan("");
}

bool ExpressionCache::mixPart(const PartBlend& part, const std::vector<double>& coords, const DrawingTransform& place,
                              bool asExtreme) const {
  project(coords, part.channels, sub_);
  std::size_t active = 0, only = 0;
  for (std::size_t e : part.emotions) {
    if (sub_[e] > kNeutralDegree) ++active, only = e;  // NaN: the default, neutral
  }
  if (active == 0) return false;
  std::vector<double>& degrees = degrees_;
  degrees = sub_;
  for (std::size_t e : part.emotions) sub_[e] = kNeutralDegree;
  for (std::size_t k = 0; k < part.emotions.size(); ++k) {
    const std::size_t e = part.emotions[k];
    if (active == 1 && e == only) {
      sub_[e] = degrees[e];
      drawAxis(part, part.axes[k], place, asExtreme, mixed_);
      return true;
    }
  }
  drawAxis(part, part.neutral, place, asExtreme, neutral_);
  mixed_ = neutral_;
  for (std::size_t k = 0; k < part.emotions.size(); ++k) {
    const std::size_t e = part.emotions[k];
    if (!(degrees[e] > kNeutralDegree)) continue;
    sub_[e] = degrees[e];
    drawAxis(part, part.axes[k], place, asExtreme, version_);
    sub_[e] = kNeutralDegree;
    addEmotionDisplacement(neutral_, version_, mixed_, asExtreme);
  }
  return true;
}

void ExpressionCache::drawAxis(const PartBlend& part, const Axis& axis, const DrawingTransform& place, bool asExtreme,
                               std::vector<Stroke>& into) const {
  axisCoords_.resize(axis.channels.size());
  for (std::size_t k = 0; k < axis.channels.size(); ++k) axisCoords_[k] = sub_[axis.channels[k]];
  Blend b = axis.surroundings.linear(axisCoords_);
  for (ExtremeWeight& w : b.weights) w.extreme = axis.extremes[w.extreme];
  if (b.nearest < axis.extremes.size()) b.nearest = axis.extremes[b.nearest];
  const std::vector<ExtremeWeight>* smooth = nullptr;
  if (part.cache.smooth()) {
    smooth_ = axis.surroundings.smooth(axisCoords_);
    for (ExtremeWeight& w : smooth_) w.extreme = axis.extremes[w.extreme];
    smooth = &smooth_;
  }
  if (asExtreme) part.cache.evaluateExtreme(b, smooth, into);
  else into.resize(part.cache.evaluateInto(b, smooth, place, into, 0));
}

std::size_t ExpressionCache::replacePart(std::uint32_t p, std::vector<Stroke>& out, std::size_t at, std::size_t n) const {
  used_.assign(mixed_.size(), 0);
  std::size_t kept = 0, hint = 0, lastOfPart = at;
  for (std::size_t i = 0; i < n; ++i) {
    Stroke& s = out[at + i];
    if (partOf_[i] == p) {
      std::size_t j = hint < mixed_.size() && mixed_[hint].id == s.id ? hint : mixed_.size();
      if (j == mixed_.size())
        for (j = 0; j < mixed_.size() && mixed_[j].id != s.id; ++j) {}
      if (j == mixed_.size()) continue;  // the mixed drawing does not show it
      std::swap(s, mixed_[j]);
      used_[j] = 1;
      hint = j + 1;
      lastOfPart = at + kept + 1;
    }
    if (kept != i) {
      std::swap(out[at + kept], s);
      std::swap(partOf_[kept], partOf_[i]);
    }
    ++kept;
  }
  // Curves the base drawing left out (hidden in the neutral) go after the part's last curve.
  for (std::size_t j = 0; j < mixed_.size(); ++j) {
    if (used_[j]) continue;
    out.insert(out.begin() + std::ptrdiff_t(lastOfPart), mixed_[j]);
    partOf_.insert(partOf_.begin() + std::ptrdiff_t(lastOfPart - at), p);
    ++lastOfPart, ++kept;
  }
  return kept;
}

std::size_t ExpressionCache::mixInto(const std::vector<double>& coords, const DrawingTransform& place,
                                     std::vector<Stroke>& out, std::size_t at, std::size_t n, bool asExtreme) const {
  bool looked = false;
  for (std::uint32_t p = 0; p < parts_.size(); ++p) {
    if (!mixPart(parts_[p], coords, place, asExtreme)) continue;
    if (!looked) {  // which part each base curve is in, once per drawing
      partOf_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        auto it = curvePart_.find(out[at + i].id);
        partOf_[i] = it == curvePart_.end() ? std::uint32_t(-1) : it->second;
      }
      looked = true;
    }
    n = replacePart(p, out, at, n);
  }
  return n;
}

std::size_t ExpressionCache::evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                                          std::vector<Stroke>& out, std::size_t at) const {
  if (parts_.empty()) return base_.evaluateInto(coords, place, out, at);
  project(coords, baseChannels_, baseCoords_);
  const std::size_t n = base_.evaluateInto(baseCoords_, place, out, at);
  return mixInto(coords, place, out, at, n, false);
}

void ExpressionCache::evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const {
  out.resize(evaluateInto(coords, DrawingTransform{}, out, 0));
}

void ExpressionCache::evaluateExtreme(const std::vector<double>& coords, std::vector<Stroke>& out) const {
  if (parts_.empty()) return base_.evaluateExtreme(coords, out);
  project(coords, baseChannels_, baseCoords_);
  base_.evaluateExtreme(baseCoords_, out);
  out.resize(mixInto(coords, DrawingTransform{}, out, 0, out.size(), true));
}

Blend ExpressionCache::blend(const std::vector<double>& coords) const {
  if (parts_.empty()) return base_.blend(coords);
  project(coords, baseChannels_, baseCoords_);
  Blend b = base_.blend(baseCoords_);
  for (ExtremeWeight& w : b.weights) w.extreme = baseExtremes_[w.extreme];
  if (b.nearest < baseExtremes_.size()) b.nearest = baseExtremes_[b.nearest];
  return b;
}

}  // namespace ink
