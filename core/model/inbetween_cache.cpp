#include "core/model/inbetween_cache.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/model/common_segments.hpp"

namespace ink {

void InbetweenCache::build(const Model& model) {
  surroundings_.build(model);
  smooth_ = model.blend == BlendMode::Smooth;
  curves_.clear();
  order_.assign(model.extremes.size(), {});
  std::size_t extremes = model.extremes.size();
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t e = 0; e < extremes; ++e) {
    for (const Stroke& s : model.extremes[e].curves) {
      auto [it, added] = index.try_emplace(s.id, curves_.size());
      if (added) curves_.push_back({s.id, std::vector<Version>(extremes)});
      Version& v = curves_[it->second].versions[e];
      if (v.present) continue;  // a duplicate id in one extreme: the first counts
      v = {true, s.visible, s.closed, s.device, s.fit, s.style, s.path};
      order_[e].push_back(it->second);
    }
  }
  // Curves missing from an extreme (an invalid model) go on top, in order of appearance.
  for (std::size_t e = 0; e < extremes; ++e)
    for (std::size_t c = 0; c < curves_.size(); ++c)
      if (!curves_[c].versions[e].present) order_[e].push_back(c);
  for (Curve& curve : curves_) {
    std::vector<const StrokePath*> paths;
    for (const Version& v : curve.versions) paths.push_back(v.present ? &v.path : nullptr);
    std::vector<StrokePath> common = commonSegments(paths);
    for (std::size_t e = 0; e < extremes; ++e) curve.versions[e].path = std::move(common[e]);
  }
}

namespace {

bool hasShape(const auto& v) { return v.present && !v.path.empty(); }

// Weights restricted to the versions that have a shape, renormalised; empty if none.
template <class Versions>
std::vector<ExtremeWeight> restricted(const std::vector<ExtremeWeight>& w, const Versions& versions) {
  std::vector<ExtremeWeight> out;
  double sum = 0;
  for (const ExtremeWeight& x : w)
    if (hasShape(versions[x.extreme])) out.push_back(x), sum += x.weight;
  if (sum <= 0) return {};
  for (ExtremeWeight& x : out) x.weight /= sum;
  return out;
}

Rgba mix(const std::vector<std::pair<Rgba, double>>& colours) {
  double r = 0, g = 0, b = 0, a = 0, sum = 0;
  for (auto [c, w] : colours) r += w * c.r, g += w * c.g, b += w * c.b, a += w * c.a, sum += w;
  if (sum <= 0) return colours.empty() ? Rgba{} : colours.front().first;
  auto unit = [&](double v) { return float(std::clamp(v / sum, 0.0, 1.0)); };
  return {unit(r), unit(g), unit(b), unit(a)};
}

}  // namespace

bool InbetweenCache::fill(const Curve& curve, const std::vector<ExtremeWeight>& linear,
                          const std::vector<ExtremeWeight>& shape, std::size_t nearest, Stroke& out) const {
  const auto& versions = curve.versions;
  double visibility = 0;
  for (const ExtremeWeight& w : linear)
    if (versions[w.extreme].present && versions[w.extreme].visible) visibility += w.weight;
  visibility = std::min(visibility, 1.0);
  if (visibility <= 0) return false;

  // Shape weights over the versions that have one; if the smooth weights touch a version
  // without, fall back to linear for this curve.
  std::vector<ExtremeWeight> w = restricted(shape, versions);
  if (w.size() != shape.size()) w = restricted(linear, versions);
  std::vector<ExtremeWeight> lw = restricted(linear, versions);
  if (w.empty() || lw.empty()) return false;

  // The reference version (drawing style, closed flag): the nearest extreme's, else the
  // heaviest contributing one.
  std::size_t ref = nearest;
  if (!hasShape(versions[ref])) {
    double top = -1;
    for (const ExtremeWeight& x : lw)
      if (x.weight > top || (x.weight == top && x.extreme < ref)) top = x.weight, ref = x.extreme;
  }
  const Version& base = versions[ref];

  std::size_t count = base.path.points.size();
  StrokePath& path = out.path;
  path.points.assign(count, Vec2{0, 0});
  path.widths.assign(count, 0.0f);
  path.alphas.assign(count, 0.0f);
  for (const ExtremeWeight& x : w) {
    const StrokePath& src = versions[x.extreme].path;
    if (src.points.size() != count) continue;  // cannot happen after commonSegments
    const double k = x.weight;
    const float kf = float(k);
    for (std::size_t i = 0; i < count; ++i) path.points[i] += k * src.points[i];
    for (std::size_t i = 0; i < count; ++i) path.widths[i] += kf * src.widths[i];
    for (std::size_t i = 0; i < count; ++i) path.alphas[i] += kf * src.alphas[i];
  }
  for (float& v : path.widths) v = std::max(v, 0.0f);
  for (float& v : path.alphas) v = std::clamp(v, 0.0f, 1.0f);

  std::vector<std::pair<Rgba, double>> colours, fills;
  for (const ExtremeWeight& x : lw) {
    colours.push_back({versions[x.extreme].style.color, x.weight});
    if (versions[x.extreme].style.fill) fills.push_back({*versions[x.extreme].style.fill, x.weight});
  }
  out.id = curve.id;
  out.device = base.device;
  out.fit = base.fit;
  out.samples.clear();
  out.style.pressure = base.style.pressure;
  out.style.color = mix(colours);
  out.style.color.a *= float(visibility);
  out.style.fill.reset();
  if (base.style.fill) {
    out.style.fill = mix(fills);
    out.style.fill->a *= float(visibility);
  }
  out.closed = base.closed;
  out.visible = true;
  return true;
}

void InbetweenCache::evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const {
  Blend blend = surroundings_.linear(coords);
  if (blend.weights.empty() || order_.empty()) return out.clear();
  std::vector<ExtremeWeight> shape = smooth_ ? surroundings_.smooth(coords) : blend.weights;
  std::size_t n = 0;
  for (std::size_t c : order_[blend.nearest]) {
    if (n == out.size()) out.emplace_back();
    if (fill(curves_[c], blend.weights, shape, blend.nearest, out[n])) ++n;
  }
  out.resize(n);
}

}  // namespace ink
