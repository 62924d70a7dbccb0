#include "core/stroke/stroke_path.hpp"

namespace ink {

float StrokePath::widthAt(std::size_t i, double t) const {
  if (segmentCount() == 0) return widths.empty() ? 0.0f : widths[0];
  const float* w = &widths[3 * i];
  return float(bernstein3(w[0], w[1], w[2], w[3], t));
}

float StrokePath::alphaAt(std::size_t i, double t) const {
  if (segmentCount() == 0) return alphas.empty() ? 1.0f : alphas[0];
  const float* a = &alphas[3 * i];
  return float(bernstein3(a[0], a[1], a[2], a[3], t));
}

void StrokePath::append(const Cubic& c, const float w[4], const float a[4]) {
  int first = points.empty() ? 0 : 1;
  for (int k = first; k < 4; ++k) {
    points.push_back(c.p[k]);
    widths.push_back(w[k]);
    alphas.push_back(a[k]);
  }
}

}  // namespace ink
