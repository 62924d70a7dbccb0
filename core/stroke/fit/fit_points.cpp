#include "core/stroke/fit/fit_points.hpp"

#include <algorithm>
#include <cmath>

namespace ink::fit {

bool sanitise(Sample& s) {
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) return false;
  s.pressure = std::isfinite(s.pressure) ? std::clamp(s.pressure, 0.0f, 1.0f) : kDefaultPressure;
  if (!std::isfinite(s.tiltX)) s.tiltX = 0;
  if (!std::isfinite(s.tiltY)) s.tiltY = 0;
  if (!std::isfinite(s.time)) s.time = 0;
  return true;
}

PressureCurve effectivePressure(const PressureCurve& pressure, Device device) {
  PressureCurve out = pressure;
  if (device != Device::Pen) out.enabled = false;
  return out;
}

bool FitPoints::push(Vec2 pos, float pressure, const PressureCurve& curve) {
  if (p.empty()) {
    origin = pos;
    p.push_back(Vec2{0, 0});
    arc.push_back(0.0);
  } else {
    Vec2 rel = pos - origin;
    double step = glm::distance(rel, p.back());
    if (step <= kDuplicateDistance) return false;
    p.push_back(rel);
    arc.push_back(arc.back() + step);
  }
  width.push_back(curve.width(pressure));
  alpha.push_back(curve.opacity(pressure));
  return true;
}

}  // namespace ink::fit
