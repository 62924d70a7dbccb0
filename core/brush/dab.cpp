#include "core/brush/dab.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/brush/dab_hash.hpp"
#include "core/brush/dab_limits.hpp"
#include "core/brush/path_measure.hpp"

namespace ink {

namespace {

constexpr double kTwoPi = 6.283185307179586;

bool finite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

// A path appendDabs can trust: consistent sizes, finite values.
bool wellFormed(const Stroke& stroke) {
  const StrokePath& p = stroke.path;
  if (p.points.empty() || (p.points.size() - 1) % 3 != 0) return false;
  if (p.widths.size() != p.points.size() || p.alphas.size() != p.points.size()) return false;
  if (!finite(p.widths) || !finite(p.alphas)) return false;
  if (!std::all_of(p.points.begin(), p.points.end(),
                   [](Vec2 q) { return std::isfinite(q.x) && std::isfinite(q.y); }))
    return false;
  const BrushStyle& b = stroke.style.brush;
  return std::isfinite(stroke.style.color.a) && std::isfinite(b.spacing) && b.spacing > 0 &&
         std::isfinite(b.jitter);
}

// Builds one dab at a place of the path; `index` keys its jitter and angle.
struct DabMaker {
  const Stroke& stroke;
  float alpha;          // colour alpha
  float jitter;         // fraction of the radius
  std::uint32_t seed;

  Dab at(Vec2 centre, float width, float pathAlpha, float fade, std::uint32_t index,
         std::uint32_t stream) const {
    Dab d;
    d.radius = std::max(width, 0.0f) * 0.5f;
    d.opacity = std::clamp(alpha * pathAlpha * fade, 0.0f, 1.0f);
    d.angle = float(kTwoPi * dab::unit(seed, index, stream + 2));
    if (jitter > 0) {
      // A point of the disc of jitter x radius, in scene axes (a frame along the curve would
      // turn abruptly at a corner and make the dabs there jump): the square of two hashes
      // mapped onto the disc (elliptical grid mapping, no trigonometry per dab). Single
      // precision is ample for an offset of a few pixels and halves the square roots' cost.
      float u = 2.0f * dab::unit(seed, index, stream) - 1, v = 2.0f * dab::unit(seed, index, stream + 1) - 1;
      float reach = jitter * d.radius;
      centre += Vec2{reach * u * std::sqrt(1 - 0.5f * v * v), reach * v * std::sqrt(1 - 0.5f * u * u)};
    }
    d.x = float(centre.x), d.y = float(centre.y);
    return d;
  }

  // One set of Bernstein weights at the place serves position, width and opacity.
  Dab onPath(dab::Place p, float fade, std::uint32_t index, std::uint32_t stream) const {
    const std::size_t i = 3 * std::size_t(p.segment);
    const Vec2* q = &stroke.path.points[i];
    const float* w = &stroke.path.widths[i];
    const float* a = &stroke.path.alphas[i];
    const double t = p.t, r = 1 - t;
    const double b0 = r * r * r, b1 = 3 * r * r * t, b2 = 3 * r * t * t, b3 = t * t * t;
    return at(b0 * q[0] + b1 * q[1] + b2 * q[2] + b3 * q[3], float(b0 * w[0] + b1 * w[1] + b2 * w[2] + b3 * w[3]),
              float(b0 * a[0] + b1 * a[1] + b2 * a[2] + b3 * a[3]), fade, index, stream);
  }
};

constexpr std::uint32_t kAlongStream = 0, kFlowStream = 8;

// Calls f(i, weight, key) for each usable flow entry: key names the dab for its jitter by its
// place and its rank among entries at the same place, so it keeps its jitter in in-betweens
// whatever other extremes' flow is merged around it.
template <class F>
void forEachFlowDab(const Stroke& stroke, F f) {
  const auto& flow = stroke.flow;
  const bool weighted = stroke.flowWeights.size() == flow.size();
  std::size_t n = std::min(flow.size(), dab::kMaxFlowDabs);
  std::uint32_t rank = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float weight = weighted ? stroke.flowWeights[i] : 1.0f;
    rank = i > 0 && flow[i] == flow[i - 1] ? rank + 1 : 0;
    if (!std::isfinite(flow[i]) || !(weight > 0)) continue;
    std::uint32_t bits;
    std::memcpy(&bits, &flow[i], sizeof bits);
    f(i, std::min(weight, 1.0f), dab::hash(bits, rank, 0x5EEDu));
  }
}

void appendDot(const Stroke& stroke, const DabMaker& make, std::vector<Dab>& out) {
  const StrokePath& p = stroke.path;
  Vec2 q = p.points[0];
  out.push_back(make.at(q, p.widths[0], p.alphas[0], 1.0f, 0, kAlongStream));
  if (stroke.style.brush.kind != BrushKind::Air) return;
  forEachFlowDab(stroke, [&](std::size_t, float weight, std::uint32_t key) {
    out.push_back(make.at(q, p.widths[0], p.alphas[0], weight, key, kFlowStream));
  });
}

}  // namespace

void appendDabs(const Stroke& stroke, std::vector<Dab>& out) {
  const BrushKind kind = stroke.style.brush.kind;
  if (kind != BrushKind::Paint && kind != BrushKind::Air) return;
  if (!wellFormed(stroke)) return;
  const BrushStyle& brush = stroke.style.brush;
  DabMaker make{stroke, stroke.style.color.a, std::max(brush.jitter, 0.0f), brush.seed};
  if (stroke.path.segmentCount() == 0) return appendDot(stroke, make, out);

  static thread_local dab::PathMeasure measure;
  if (!measure.build(stroke.path, brush.spacing)) return;
  // Past the cap the spacing stretches (continuously) so the stroke keeps kMaxDabsAlong dabs.
  const double total = measure.totalU();
  const double stretch = std::max(1.0, total / double(dab::kMaxDabsAlong));
  const double last = total / stretch;
  const auto whole = std::uint32_t(std::floor(last));
  for (std::uint32_t k = 0; k <= whole; ++k)
    out.push_back(make.onPath(measure.atU(k * stretch), 1.0f, k, kAlongStream));
  // The next dab rides the tip while the stroke grows towards it, fading in: no popping.
  float fade = float(last - whole);
  if (fade > 0) out.push_back(make.onPath(measure.atU(total), fade, whole + 1, kAlongStream));

  if (kind != BrushKind::Air || stroke.flow.empty()) return;
  measure.rewind();
  const double length = measure.totalS();
  forEachFlowDab(stroke, [&](std::size_t i, float weight, std::uint32_t key) {
    double at = std::clamp(double(stroke.flow[i]), 0.0, 1.0) * length;
    out.push_back(make.onPath(measure.atS(at), weight, key, kFlowStream));
  });
}

}  // namespace ink
