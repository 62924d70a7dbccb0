// flowFromSamples: where an airbrush dwelt and how much paint flowed there.
#include <algorithm>
#include <cmath>

#include "core/brush/dab.hpp"
#include "core/brush/dab_limits.hpp"
#include "core/brush/path_measure.hpp"

namespace ink {

namespace {

// The fitted path as a polyline through its tabulated knots, with arc length at each vertex:
// enough to say where along the path (as a fraction) a held pen position lies.
struct Outline {
  std::vector<Vec2> at;
  std::vector<double> s;
  double length = 0;

  Outline(const StrokePath& path) {
    dab::PathMeasure measure;
    if (path.segmentCount() == 0 || !measure.build(path, 1.0)) return;
    length = measure.totalS();
    const double h = 1.0 / dab::kKnotsPerSegment;
    double run = 0;
    for (std::size_t i = 0; i < path.segmentCount(); ++i) {
      Cubic c = path.segment(i);
      for (int j = i == 0 ? 0 : 1; j <= dab::kKnotsPerSegment; ++j) {
        at.push_back(c.at(j * h));
        if (at.size() > 1) run += glm::length(at.back() - at[at.size() - 2]);
        s.push_back(run);
      }
    }
    // Chords are a touch shorter than the arcs: scale so the fractions end at exactly 1.
    if (run > 0) for (double& x : s) x *= 1.0 / run;
  }

  // Arc-length fraction of the point of the polyline nearest q.
  float fractionNear(Vec2 q) const {
    if (at.size() < 2) return 0.0f;
    double best = INFINITY, where = 0;
    for (std::size_t i = 0; i + 1 < at.size(); ++i) {
      Vec2 a = at[i], d = at[i + 1] - a;
      double dd = glm::dot(d, d);
      double x = dd > 0 ? std::clamp(glm::dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
      double dist = lengthSquared(a + x * d - q);
      if (dist < best) best = dist, where = s[i] + x * (s[i + 1] - s[i]);
    }
    return float(std::clamp(where, 0.0, 1.0));
  }
};

bool finiteSample(const Sample& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.time) && std::isfinite(s.pressure);
}

}  // namespace

std::vector<float> flowFromSamples(const Stroke& stroke) {
  return flowFromSamples(stroke.samples, stroke.path, stroke.style);
}

std::vector<float> flowFromSamples(const std::vector<Sample>& samples, const StrokePath& path,
                                   const StrokeStyle& style) {
  std::vector<float> flow;
  const BrushStyle& brush = style.brush;
  if (brush.kind != BrushKind::Air || samples.empty()) return flow;
  if (!(brush.flowRate > 0) || !std::isfinite(brush.flowRate) || !(brush.spacing > 0)) return flow;
  if (!std::all_of(samples.begin(), samples.end(), finiteSample)) return flow;

  const double period = 1000.0 / brush.flowRate;  // ms between flow dabs
  Outline outline(path);
  std::size_t anchor = 0;  // where the pen came to rest
  double held = 0;         // ms held near the anchor not yet turned into dabs
  float place = -1;        // the anchor's fraction along the path, found on its first dab
  for (std::size_t i = 1; i < samples.size() && flow.size() < dab::kMaxFlowDabs; ++i) {
    const Sample& a = samples[anchor];
    double reach = brush.spacing * style.pressure.width(a.pressure);
    if (std::hypot(samples[i].x - a.x, samples[i].y - a.y) > reach) {
      anchor = i, held = 0, place = -1;  // the pen moved on: the curve's own dabs cover it
      continue;
    }
    held += std::max(0.0, samples[i].time - samples[i - 1].time);
    while (held >= period && flow.size() < dab::kMaxFlowDabs) {
      if (place < 0) place = outline.fractionNear({a.x, a.y});
      flow.push_back(place);
      held -= period;
    }
  }
  // Ascending, as Stroke::flow is kept (a stroke can come back over an earlier place).
  std::sort(flow.begin(), flow.end());
  return flow;
}

}  // namespace ink
