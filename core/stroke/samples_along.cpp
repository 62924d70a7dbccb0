#include "core/stroke/samples_along.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

std::vector<Sample> samplesAlong(const std::vector<Sample>& drawn, const StrokePath& path) {
  if (drawn.empty() || path.points.empty()) return {};
  // The path flattened finely enough for placing samples (a few px at most on a drawn curve).
  constexpr int kSteps = 32;
  std::vector<Vec2> line{path.points.front()};
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const Cubic c = path.segment(i);
    for (int k = 1; k <= kSteps; ++k) line.push_back(c.at(double(k) / kSteps));
  }
  std::vector<double> along(line.size(), 0.0);
  for (std::size_t k = 1; k < line.size(); ++k) along[k] = along[k - 1] + glm::distance(line[k - 1], line[k]);
  std::vector<double> sampleAt(drawn.size(), 0.0);
  for (std::size_t k = 1; k < drawn.size(); ++k)
    sampleAt[k] = sampleAt[k - 1] + std::hypot(drawn[k].x - drawn[k - 1].x, drawn[k].y - drawn[k - 1].y);
  const double total = along.back(), drawnTotal = sampleAt.back();
  std::vector<Sample> out = drawn;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double at = (drawnTotal > 0 ? sampleAt[k] / drawnTotal : 0.0) * total;
    const std::size_t i = std::size_t(std::lower_bound(along.begin(), along.end(), at) - along.begin());
    Vec2 p = line.back();
    if (i == 0) p = line.front();
    else if (i < line.size()) {
      const double span = along[i] - along[i - 1];
      p = glm::mix(line[i - 1], line[i], span > 0 ? (at - along[i - 1]) / span : 0.0);
    }
    out[k].x = p.x;
    out[k].y = p.y;
  }
  return out;
}

}  // namespace ink
