#include "core/stroke/pen_lean.hpp"

#include <algorithm>
#include <cmath>

#include "core/stroke/sample_arc.hpp"

namespace ink {

namespace {
constexpr double kDegrees = 3.141592653589793 / 180.0;
constexpr double kMaxStretch = 4.0;
}  // namespace

Vec2 leanOfTilt(double tiltX, double tiltY) {
  if (!std::isfinite(tiltX) || !std::isfinite(tiltY)) return {0, 0};
  const double tx = std::clamp(tiltX, -90.0, 90.0) * kDegrees, ty = std::clamp(tiltY, -90.0, 90.0) * kDegrees;
  const double x = std::sin(tx) * std::cos(ty), y = std::cos(tx) * std::sin(ty), z = std::cos(tx) * std::cos(ty);
  const double length = std::sqrt(x * x + y * y + z * z);
  if (length < 1e-12) return glm::normalize(Vec2{tiltX, tiltY});  // both at +-90: lying flat
  return Vec2{x, y} / length;
}

void tiltOfLean(Vec2 lean, float& tiltX, float& tiltY) {
  const double length = std::min(glm::length(lean), 1.0);
  const double up = std::sqrt(std::max(0.0, 1 - length * length));  // sin(altitude)
  tiltX = float(std::atan2(lean.x, up) / kDegrees);
  tiltY = float(std::atan2(lean.y, up) / kDegrees);
}

Vec2 turnedLean(Vec2 lean, double a, double b, double c, double d) {
  const double length = glm::length(lean);
  const Vec2 mapped{a * lean.x + b * lean.y, c * lean.x + d * lean.y};
  const double m = glm::length(mapped);
  return m > 0 && std::isfinite(m) ? mapped * (length / m) : lean;
}

std::vector<float> leanFromSamples(const std::vector<Sample>& samples) {
  std::vector<float> out;
  bool leans = false;
  for (const Sample& s : samples) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.tiltX) || !std::isfinite(s.tiltY)) return out;
    leans = leans || s.tiltX != 0 || s.tiltY != 0;
  }
  if (!leans) return out;
  const std::vector<double> way = travelled(samples, 0.5);
  const double total = way.back();
  const std::size_t knots = std::clamp<std::size_t>(std::size_t(std::ceil(total / kLeanKnotSpacing)) + 1, 2, kMaxLeanKnots);
  // Each sample adds its lean to the two knots around it (hat weights): tilt sensors report
  // whole degrees and jitter, and the mean over a knot's neighbourhood smooths that.
  std::vector<Vec2> sum(knots, Vec2{0, 0});
  std::vector<double> weight(knots, 0.0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double at = total > 0 ? way[i] / total * double(knots - 1) : 0.0;
    const std::size_t k = std::min(std::size_t(at), knots - 2);
    const double f = std::clamp(at - double(k), 0.0, 1.0);
    const Vec2 l = leanOfTilt(samples[i].tiltX, samples[i].tiltY);
    sum[k] += (1 - f) * l, weight[k] += 1 - f;
    sum[k + 1] += f * l, weight[k + 1] += f;
  }
  // Knots no sample reached (a fast stroke, samples far apart) take their neighbours' values.
  std::vector<Vec2> value(knots);
  std::vector<bool> known(knots);
  for (std::size_t k = 0; k < knots; ++k)
    if ((known[k] = weight[k] > 1e-9)) value[k] = sum[k] / weight[k];
  for (std::size_t k = 0; k < knots; ++k) {
    if (known[k]) continue;
    std::size_t lo = k, hi = k;
    while (lo > 0 && !known[lo]) --lo;
    while (hi + 1 < knots && !known[hi]) ++hi;
    if (!known[lo]) value[k] = value[hi];
    else if (!known[hi]) value[k] = value[lo];
    else value[k] = glm::mix(value[lo], value[hi], double(k - lo) / double(hi - lo));
  }
  out.reserve(2 * knots);
  for (const Vec2& v : value) out.push_back(float(v.x)), out.push_back(float(v.y));
  return out;
}

Vec2 leanAt(const std::vector<float>& track, double fraction) {
  const std::size_t knots = track.size() / 2;
  if (knots < 2 || track.size() % 2) return knots == 1 ? Vec2{track[0], track[1]} : Vec2{0, 0};
  const double at = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * double(knots - 1);
  const std::size_t k = std::min(std::size_t(at), knots - 2);
  const double f = at - double(k);
  return glm::mix(Vec2{track[2 * k], track[2 * k + 1]}, Vec2{track[2 * k + 2], track[2 * k + 3]}, f);
}

std::vector<float> resampledLean(const std::vector<float>& track, std::size_t knots) {
  std::vector<float> out(2 * knots, 0.0f);
  if (track.empty()) return out;
  for (std::size_t k = 0; k < knots; ++k) {
    Vec2 v = leanAt(track, knots > 1 ? double(k) / double(knots - 1) : 0.0);
    out[2 * k] = float(v.x), out[2 * k + 1] = float(v.y);
  }
  return out;
}

TipPose tipPose(Vec2 lean, const BrushStyle& brush) {
  TipPose pose;
  const double length = std::min(glm::length(lean), 1.0);
  if (!std::isfinite(length)) return pose;
  pose.angle = length > 0 ? float(std::atan2(lean.y, lean.x)) : 0.0f;
  const double amount = std::clamp(double(brush.tiltStretch), 0.0, 1.0);
  const double sine = std::sqrt(std::max(0.0, 1 - length * length));  // sin(altitude)
  const double nib = sine > 1 / kMaxStretch ? 1 / sine : kMaxStretch;
  pose.stretch = float(1 + amount * (nib - 1));
  return pose;
}

}  // namespace ink
