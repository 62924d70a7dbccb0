#include "core/stroke/sample_arc.hpp"

#include <cmath>

namespace ink {

std::vector<double> travelled(const std::vector<Sample>& samples, double still) {
  std::vector<double> out;
  out.reserve(samples.size());
  double run = 0;
  std::size_t anchor = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d = std::hypot(samples[i].x - samples[anchor].x, samples[i].y - samples[anchor].y);
    if (i > 0 && d > still) run += d, anchor = i;
    out.push_back(run);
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
