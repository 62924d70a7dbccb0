#include "core/stroke/stroke_style.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
float shaped(float pressure, float gamma) {
  float p = std::isfinite(pressure) ? std::clamp(pressure, 0.0f, 1.0f) : 0.5f;
  return std::pow(p, std::clamp(gamma, 0.1f, 10.0f));
}
}  // namespace

float PressureCurve::width(float pressure) const {
  if (!enabled) return maxWidth;
  return minWidth + (maxWidth - minWidth) * shaped(pressure, gamma);
}

float PressureCurve::opacity(float pressure) const {
  if (!enabled || !drivesOpacity) return 1.0f;
  return minOpacity + (1.0f - minOpacity) * shaped(pressure, gamma);
}

}  // namespace ink
