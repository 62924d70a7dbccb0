#include "core/model/inbetween_cache.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "core/stroke/pen_lean.hpp"
#include "core/model/weighted_sum.hpp"

// The per-frame blending; building the cache is in inbetween_cache_build.cpp.
namespace ink {

namespace {

// Weights restricted to the versions that have a shape, renormalised; empty if none. Written
// into `out`, reusing its memory.
template <class Shaped>
void restrict(const std::vector<ExtremeWeight>& w, Shaped shaped, std::vector<ExtremeWeight>& out) {
  out.clear();
  double sum = 0;
  for (const ExtremeWeight& x : w)
    if (shaped(x.extreme)) out.push_back(x), sum += x.weight;
  if (sum <= 0) return out.clear();
  for (ExtremeWeight& x : out) x.weight /= sum;
}

// Shape weights over the versions that have one; if they leave out a version the weights
// touch (or cancel out), linear weights instead.
template <class Shaped>
void restrictShape(const std::vector<ExtremeWeight>& shape, const std::vector<ExtremeWeight>& linear,
                   Shaped shaped, std::vector<ExtremeWeight>& out) {
  restrict(shape, shaped, out);
  if (out.size() != shape.size()) restrict(linear, shaped, out);
}

// The weighted mean in straight RGBA of the colours `pick` gives (nullptr: none) for the
// weighted extremes; with no weight at all, the first such colour.
template <class Pick>
Rgba mix(const std::vector<ExtremeWeight>& weights, Pick pick) {
  double r = 0, g = 0, b = 0, a = 0, sum = 0;
  const Rgba* first = nullptr;
  for (const ExtremeWeight& x : weights) {
    const Rgba* c = pick(x.extreme);
    if (!c) continue;
    if (!first) first = c;
    const double w = x.weight;
    r += w * c->r, g += w * c->g, b += w * c->b, a += w * c->a, sum += w;
  }
  if (sum <= 0) return first ? *first : Rgba{};
  auto unit = [&](double v) { return float(std::clamp(v / sum, 0.0, 1.0)); };
  return {unit(r), unit(g), unit(b), unit(a)};
}

// The brush of the reference version, its numbers (spacing above all: it sets where every dab
// goes) blended with the linear weights so they change continuously too.
template <class Pick>
void mixBrush(const BrushStyle& base, const std::vector<ExtremeWeight>& weights, Pick pick, BrushStyle& out) {
  out = base;
  double softness = 0, spacing = 0, flowRate = 0, jitter = 0, tiltStretch = 0, sum = 0;
  for (const ExtremeWeight& x : weights) {
    const BrushStyle& b = *pick(x.extreme);
    softness += x.weight * b.softness, spacing += x.weight * b.spacing;
    flowRate += x.weight * b.flowRate, jitter += x.weight * b.jitter, sum += x.weight;
    tiltStretch += x.weight * b.tiltStretch;
  }
  if (!(sum > 0)) return;
  out.softness = float(softness / sum), out.spacing = float(spacing / sum);
  out.flowRate = float(flowRate / sum), out.jitter = float(jitter / sum);
  out.tiltStretch = float(tiltStretch / sum);
}

// Airbrush flow of an in-between: every weighted extreme's flow ticks, one run each
// (Stroke::flowRuns), at the extreme's weight (Stroke::flowWeights). The paint that flowed in
// each extreme fades with its weight instead of dabs popping when the counts differ.
template <class Pick>
void mixFlow(const std::vector<ExtremeWeight>& weights, Pick pick, Stroke& out) {
  out.flow.clear();
  out.flowWeights.clear();
  out.flowRuns.clear();
  for (const ExtremeWeight& x : weights) {
    const std::vector<float>& flow = *pick(x.extreme);
    if (x.weight <= 0 || flow.size() < 2) continue;
    out.flowRuns.push_back(std::uint32_t(out.flow.size()));
    out.flow.insert(out.flow.end(), flow.begin(), flow.end());
    out.flowWeights.insert(out.flowWeights.end(), flow.size(), float(x.weight));
  }
  if (out.flowRuns.size() < 2) out.flowRuns.clear();
}

// The pen's lean of an in-between: the weighted sum of the extremes' tracks, resampled to the
// finest of them (an extreme without one leans upright), so the tip turns continuously.
template <class Pick>
void mixLean(const std::vector<ExtremeWeight>& weights, Pick pick, std::vector<float>& out) {
  std::size_t knots = 0;
  for (const ExtremeWeight& x : weights)
    if (x.weight > 0) knots = std::max(knots, pick(x.extreme)->size() / 2);
  out.assign(2 * knots, 0.0f);
  if (knots == 0) return;
  for (const ExtremeWeight& x : weights) {
    const std::vector<float>& lean = *pick(x.extreme);
    if (x.weight <= 0 || lean.empty()) continue;
    const std::vector<float> same = lean.size() == out.size() ? lean : resampledLean(lean, knots);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += float(x.weight) * same[i];
  }
}

// The weighted sums of m <= kFusedSources sources into `path` (control points placed, widths,
// opacities), the kernels inlined here once for both blendFused and fill's shared sources.
[[gnu::noinline]] void blendSources(const Vec2* const* ps, const float* const* ws, const float* const* as,
                                    const double* k, const float* kf, std::size_t m, std::size_t count,
                                    const DrawingTransform& place, StrokePath& path, bool withPoints) {
  if (withPoints) placedPoints(path.points.data(), ps, k, m, count, place);
  blendWidths(path.widths.data(), ws, kf, m, count, place);
  blendOpacities(path.alphas.data(), as, kf, m, count);
}

}  // namespace

struct InbetweenCache::Weights {
  const std::vector<ExtremeWeight>& linear;  // the blend (visibility, colours)
  const std::vector<ExtremeWeight>& shape;   // control points, widths, opacities
  std::vector<ExtremeWeight>& shapeAll;      // restricted, for curves shaped everywhere
  std::vector<ExtremeWeight>& linearAll;
  std::vector<ExtremeWeight>& shapeSome;     // the same for any other curve
  std::vector<ExtremeWeight>& linearSome;
  // What is the same for every uniform, always seen curve (Curve::uniform, alwaysSeen): the
  // visibility, and the fused blend's sources (shapeAll's nonzero weights; fused only if at most
  // kFusedSources), as fill and blendFused would find them curve by curve.
  double seenAll = 0;
  bool fused = false;
  std::size_t sources = 0;
  std::size_t extreme[kFusedSources] = {};
  double k[kFusedSources] = {};
  float kf[kFusedSources] = {};
  void share();
};

void InbetweenCache::Weights::share() {
  seenAll = 0;
  for (const ExtremeWeight& w : linear) seenAll += w.weight;
  sources = 0;
  fused = true;
  for (const ExtremeWeight& x : shapeAll) {
    if (x.weight == 0) continue;
    if (sources == kFusedSources) {
      fused = false;
      break;
    }
    extreme[sources] = x.extreme, k[sources] = x.weight, kf[sources] = float(x.weight);
    ++sources;
  }
}

// Up to kFusedSources contributing versions: one pass per array. Zero weights add nothing
// (to a sum that is never -0) and are left out. False if there are more sources.
bool InbetweenCache::blendFused(const std::vector<Version>& versions, const std::vector<ExtremeWeight>& w,
                                std::size_t count, const DrawingTransform& place, StrokePath& path,
                                bool withPoints) const {
  const Vec2* ps[kFusedSources];
  const float *ws[kFusedSources], *as[kFusedSources];
  double k[kFusedSources];
  float kf[kFusedSources];
  std::size_t m = 0;
  for (const ExtremeWeight& x : w) {
    const Version& v = versions[x.extreme];
    if (x.weight == 0 || v.count != count) continue;  // counts always agree after commonSegments
    if (m == kFusedSources) return false;
    ps[m] = points_.data() + v.first, ws[m] = widths_.data() + v.first, as[m] = alphas_.data() + v.first;
    k[m] = x.weight, kf[m] = float(x.weight);
    ++m;
  }
  blendSources(ps, ws, as, k, kf, m, count, place, path, withPoints);
  return true;
}

// Any number of versions, one weighted array at a time (smooth blends on grids of 2+ axes).
void InbetweenCache::blendEach(const std::vector<Version>& versions, const std::vector<ExtremeWeight>& w,
                               std::size_t count, const DrawingTransform& place, StrokePath& path,
                               bool withPoints) const {
  if (withPoints) std::fill(path.points.begin(), path.points.end(), Vec2{0, 0});
  std::fill(path.widths.begin(), path.widths.end(), 0.0f);
  std::fill(path.alphas.begin(), path.alphas.end(), 0.0f);
  double* points = glm::value_ptr(path.points[0]);
  float* widths = path.widths.data();
  float* alphas = path.alphas.data();
  for (const ExtremeWeight& x : w) {
    const Version& v = versions[x.extreme];
    if (v.count != count) continue;
    const double k = x.weight;
    const float kf = float(k);
    const double* sp = glm::value_ptr(points_[v.first]);
    const float* sw = widths_.data() + v.first;
    const float* sa = alphas_.data() + v.first;
    if (withPoints)
      for (std::size_t i = 0; i < 2 * count; ++i) points[i] += k * sp[i];
    for (std::size_t i = 0; i < count; ++i) widths[i] += kf * sw[i];
    for (std::size_t i = 0; i < count; ++i) alphas[i] += kf * sa[i];
  }
  for (std::size_t i = 0; i < count; ++i) widths[i] = std::max(widths[i], 0.0f);
  for (std::size_t i = 0; i < count; ++i) alphas[i] = std::clamp(alphas[i], 0.0f, 1.0f);
  if (!place.identity) {
    if (withPoints)
      for (Vec2& q : path.points) q = place(q);
    for (std::size_t i = 0; i < count; ++i) widths[i] *= place.widthScale;
  }
}

bool InbetweenCache::fill(const Curve& curve, const Weights& weights, std::size_t nearest,
                          const DrawingTransform& place, Stroke& out, bool asExtreme, bool withPoints) const {
  const auto& versions = curve.versions;
  double visibility = 0;
  if (curve.alwaysSeen) {
    visibility = weights.seenAll;
  } else {
    for (const ExtremeWeight& w : weights.linear)
      if (versions[w.extreme].present && versions[w.extreme].visible) visibility += w.weight;
  }
  visibility = std::min(visibility, 1.0);
  if (visibility <= 0 && !asExtreme) return false;

  const std::vector<ExtremeWeight>* w = &weights.shapeAll;
  const std::vector<ExtremeWeight>* lw = &weights.linearAll;
  if (!curve.allShaped) {
    auto shaped = [&](std::size_t e) { return versions[e].shaped(); };
    restrictShape(weights.shape, weights.linear, shaped, weights.shapeSome);
    restrict(weights.linear, shaped, weights.linearSome);
    w = &weights.shapeSome, lw = &weights.linearSome;
  }
  if (w->empty() || lw->empty()) {
    if (!asExtreme) return false;
    // No contributing shape: the curve stays as the nearest extreme (or its first version) has it.
    std::size_t ref = versions[nearest].present ? nearest : 0;
    while (ref < versions.size() && !versions[ref].present) ++ref;
    if (ref == versions.size()) return false;
    const Version& v = versions[ref];
    out = Stroke{};
    out.id = curve.id;
    out.device = v.device, out.fit = v.fit, out.style = v.style, out.closed = v.closed;
    out.flow = v.flow, out.lean = v.lean;
    out.visible = visibility >= 0.5;
    return true;
  }

  // The reference version (drawing style, closed flag): the nearest extreme's, else the
  // heaviest contributing one.
  std::size_t ref = nearest;
  if (!versions[ref].shaped()) {
    double top = -1;
    for (const ExtremeWeight& x : *lw)
      if (x.weight > top || (x.weight == top && x.extreme < ref)) top = x.weight, ref = x.extreme;
  }
  const Version& base = versions[ref];

  // Sum of weight × version, in the weights' order, straight into the output's memory.
  const std::size_t count = base.count;
  StrokePath& path = out.path;
  path.points.resize(count);
  path.widths.resize(count);
  path.alphas.resize(count);
  if (curve.uniform && weights.fused) {
    // blendFused's sum with the sources found once for the in-between.
    const std::size_t m = weights.sources;
    const Vec2* ps[kFusedSources];
    const float *ws[kFusedSources], *as[kFusedSources];
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t at = curve.first + weights.extreme[j] * count;
      ps[j] = points_.data() + at, ws[j] = widths_.data() + at, as[j] = alphas_.data() + at;
    }
    blendSources(ps, ws, as, weights.k, weights.kf, m, count, place, path, withPoints);
  } else if (!blendFused(versions, *w, count, place, path, withPoints)) {
    blendEach(versions, *w, count, place, path, withPoints);
  }

  if (out.id != curve.id) out.id = curve.id;
  out.device = base.device;
  out.fit = base.fit;
  out.samples.clear();
  out.style.pressure = base.style.pressure;
  if (curve.oneLook) out.style.brush = base.style.brush;  // what the blend would give, exactly
  else mixBrush(base.style.brush, *lw, [&](std::size_t e) { return &versions[e].style.brush; }, out.style.brush);
  if (base.style.brush.kind == BrushKind::Air) {
    mixFlow(*lw, [&](std::size_t e) { return &versions[e].flow; }, out);
  } else {
    out.flow.clear();
    out.flowWeights.clear();
    out.flowRuns.clear();
  }
  if (base.style.brush.kind != BrushKind::Solid && usesTilt(out.style.brush))
    mixLean(*lw, [&](std::size_t e) { return &versions[e].lean; }, out.lean);
  else
    out.lean.clear();
  // An extreme holds one run of flow ticks: its reference version's.
  if (asExtreme && base.style.brush.kind == BrushKind::Air) {
    out.flow = base.flow;
    out.flowWeights.clear();
    out.flowRuns.clear();
  }
  const float fade = asExtreme ? 1.0f : float(visibility);
  if (curve.oneLook) {
    out.style.color = base.style.color;
    out.style.fill = base.style.fill;
  } else {
    out.style.color = mix(*lw, [&](std::size_t e) { return &versions[e].style.color; });
    out.style.fill.reset();
    if (base.style.fill)
      out.style.fill = mix(*lw, [&](std::size_t e) { return versions[e].style.fill ? &*versions[e].style.fill : nullptr; });
  }
  out.style.color.a *= fade;
  if (out.style.fill) out.style.fill->a *= fade;
  out.closed = base.closed;
  out.visible = asExtreme ? visibility >= 0.5 : true;
  return true;
}

std::size_t InbetweenCache::evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                                         std::vector<Stroke>& out, std::size_t at) const {
  return evaluateInto(coords, place, out, at, SIZE_MAX);
}

std::size_t InbetweenCache::evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                                         std::vector<Stroke>& out, std::size_t at, std::size_t redrawn) const {
  Blend& blend = scratch_.blend;
  surroundings_.linearInto(coords, blend);
  if (blend.weights.empty() || order_.empty()) return 0;
  if (smooth_) surroundings_.smoothInto(coords, scratch_.smooth);
  return evaluateInto(blend, smooth_ ? &scratch_.smooth : nullptr, place, out, at, redrawn);
}

std::size_t InbetweenCache::curveIndex(const std::string& id) const {
  for (std::size_t c = 0; c < curves_.size(); ++c)
    if (curves_[c].id == id) return c;
  return curves_.size();
}

std::size_t InbetweenCache::evaluateInto(const Blend& blend, const std::vector<ExtremeWeight>* smooth,
                                         const DrawingTransform& place, std::vector<Stroke>& out, std::size_t at,
                                         std::size_t redrawn) const {
  if (blend.weights.empty() || order_.empty()) return 0;
  Scratch& s = scratch_;
  Weights weights{blend.weights, smooth ? *smooth : blend.weights, s.shapeAll, s.linearAll, s.shapeSome, s.linearSome};
  auto shaped = [](std::size_t) { return true; };
  restrictShape(weights.shape, weights.linear, shaped, weights.shapeAll);
  restrict(weights.linear, shaped, weights.linearAll);
  weights.share();

  std::vector<std::size_t>& order = s.order;
  orders_.order(OrderFacts{order_, place_, seen_, hiddenRow_, overlaps_}, blend.weights, blend.nearest, order);

  if (out.size() < at) out.resize(at);
  std::size_t n = 0;
  for (std::size_t c : order) {
    if (at + n == out.size()) out.emplace_back();
    if (fill(curves_[c], weights, blend.nearest, place, out[at + n], false, c != redrawn)) ++n;
  }
  return n;
}

void InbetweenCache::evaluateExtreme(const std::vector<double>& coords, std::vector<Stroke>& out) const {
  out.clear();
  const Blend blend = surroundings_.linear(coords);
  if (blend.weights.empty() || order_.empty()) return;
  std::vector<ExtremeWeight> smooth;
  if (smooth_) smooth = surroundings_.smooth(coords);
  evaluateExtreme(blend, smooth_ ? &smooth : nullptr, out);
}

void InbetweenCache::evaluateExtreme(const Blend& blend, const std::vector<ExtremeWeight>* smooth,
                                     std::vector<Stroke>& out) const {
  out.clear();
  if (blend.weights.empty() || order_.empty()) return;
  std::vector<ExtremeWeight> shapeAll, linearAll, shapeSome, linearSome;
  Weights weights{blend.weights, smooth ? *smooth : blend.weights, shapeAll, linearAll, shapeSome, linearSome};
  auto shaped = [](std::size_t) { return true; };
  restrictShape(weights.shape, weights.linear, shaped, weights.shapeAll);
  restrict(weights.linear, shaped, weights.linearAll);
  weights.share();
  for (std::size_t c : order_[blend.nearest]) {
    out.emplace_back();
    if (!fill(curves_[c], weights, blend.nearest, DrawingTransform{}, out.back(), true)) out.pop_back();
  }
}

void InbetweenCache::evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const {
  out.resize(evaluateInto(coords, DrawingTransform{}, out, 0));
}

}  // namespace ink
