// flowFromSamples: the airbrush's flow ticks, where the pen was at each tick of the flow rate.
#include <algorithm>
#include <cmath>

#include "core/brush/dab.hpp"
#include "core/brush/dab_limits.hpp"
#include "core/stroke/sample_arc.hpp"

namespace ink {

namespace {

bool finiteSample(const Sample& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.time) && std::isfinite(s.pressure);
}

}  // namespace

std::vector<float> flowFromSamples(const Stroke& stroke) {
  return flowFromSamples(stroke.samples, stroke.path, stroke.style);
}

std::vector<float> flowFromSamples(const std::vector<Sample>& samples, const StrokePath&,
                                   const StrokeStyle& style) {
  std::vector<float> flow;
  const BrushStyle& brush = style.brush;
  if (brush.kind != BrushKind::Air || samples.size() < 2) return flow;
  if (!(brush.flowRate > 0) || !std::isfinite(brush.flowRate) || !(brush.spacing > 0)) return flow;
  if (!std::all_of(samples.begin(), samples.end(), finiteSample)) return flow;

  // The pen's way along the stroke, a hand's tremor while it rests left out: moves count once
  // the pen is a spacing (at half pressure's width, half a pixel at least) from where it last
  // moved from, and then count whole, so a slow stroke loses no way, it only lags by that much.
  const double still = std::max(0.5, double(brush.spacing) * style.pressure.width(0.5f));
  const std::vector<double> at = travelledFractions(samples, still);
  const double period = 1000.0 / brush.flowRate;  // ms between ticks
  const double start = samples.front().time, end = samples.back().time;
  const double ticks = std::floor((end - start) / period);
  if (!(ticks >= 1)) return flow;
  const std::size_t n = std::size_t(std::min(ticks, double(dab::kMaxFlowDabs))) + 1;
  flow.reserve(n);
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = start + double(k) * period;
    while (i + 1 < samples.size() && samples[i + 1].time <= t) ++i;
    // Between the samples around the tick, the place moves linearly with time.
    double place = at[i];
    if (i + 1 < samples.size()) {
      const double dt = samples[i + 1].time - samples[i].time;
      if (dt > 0) place += (at[i + 1] - at[i]) * std::clamp((t - samples[i].time) / dt, 0.0, 1.0);
    }
    flow.push_back(float(std::clamp(place, 0.0, 1.0)));
  }
  // Ascending, as Stroke::flow is kept (times ascend, so they already do but for rounding).
  for (std::size_t k = 1; k < flow.size(); ++k) flow[k] = std::max(flow[k], flow[k - 1]);
  return flow;
}

}  // namespace ink
