#include "core/stroke/sample_arc.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

std::vector<double> travelled(const std::vector<Sample>& samples, double still) {
  std::vector<double> out(samples.size(), 0.0);
  double run = 0;
  std::size_t anchor = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const Sample &a = samples[anchor], &s = samples[i];
    const double d = std::hypot(s.x - a.x, s.y - a.y);
    if (d > still) {
      // The move is shared out over the samples since the anchor, by time (by count if the
      // clock stood still), so the way rises smoothly instead of in steps of `still`.
      const double span = s.time - a.time;
      for (std::size_t k = anchor + 1; k <= i; ++k) {
        const double f = span > 0 ? (samples[k].time - a.time) / span : double(k - anchor) / double(i - anchor);
        out[k] = run + d * std::clamp(f, 0.0, 1.0);
      }
      run += d, anchor = i;
    } else {
      out[i] = run;
    }
  }
  return out;
}

std::vector<double> travelledFractions(const std::vector<Sample>& samples, double still) {
  std::vector<double> out = travelled(samples, still);
  const double total = out.empty() ? 0 : out.back();
  for (double& x : out) x = total > 0 ? x / total : 0.0;
  return out;
}

}  // namespace ink
