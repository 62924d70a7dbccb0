#include "core/group/group_limits.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

double outside(double v, double lo, double hi) { return v < lo ? lo - v : v > hi ? v - hi : 0.0; }

std::string shown(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

double limitedAngle(const GroupLimits& limits, double degrees) {
  if (!limits.on) return degrees;
  if (!std::isfinite(degrees)) degrees = 0;
  const double lo = limits.min, hi = limits.max;
  // The equivalents of the angle around the range's middle; the one inside (or nearest).
  const double w = degrees + 360.0 * std::round((0.5 * (lo + hi) - degrees) / 360.0);
  double best = degrees, gap = outside(degrees, lo, hi);
  for (double k : {-1.0, 0.0, 1.0}) {
    const double c = w + 360.0 * k, d = outside(c, lo, hi);
    if (d < gap || (d == gap && std::abs(c - degrees) < std::abs(best - degrees))) best = c, gap = d;
  }
  return gap == 0 ? best : std::clamp(best, lo, hi);
}

std::string groupLimitsProblem(const GroupLimits& l) {
  if (!std::isfinite(l.min) || !std::isfinite(l.max)) return "a joint limit needs a number of degrees";
  if (std::abs(l.min) > kMaxGroupLimitDegrees || std::abs(l.max) > kMaxGroupLimitDegrees)
    return "joint limits lie within -360..360 degrees";
  if (l.min > l.max) return "the least angle " + shown(l.min) + " is above the greatest " + shown(l.max);
  return {};
}

}  // namespace ink
