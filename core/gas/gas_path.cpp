#include "core/gas/gas_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/gas/acceleration_curve.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink {
namespace {

constexpr std::size_t kLast = GasPath::kStations - 1;

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// `n` points at evenly spaced arc-length fractions of a polyline (first and last kept).
std::vector<Vec2> stationsAlong(const std::vector<Vec2>& line, std::size_t n, double& length) {
  std::vector<double> at(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) at[i] = at[i - 1] + glm::length(line[i] - line[i - 1]);
  length = at.back();
  std::vector<Vec2> out(n);
  std::size_t i = 1;
  for (std::size_t j = 0; j < n; ++j) {
    const double want = length * double(j) / double(n - 1);
    while (i + 1 < line.size() && at[i] < want) ++i;
    const double piece = at[i] - at[i - 1];
    const double t = piece > 0 ? std::clamp((want - at[i - 1]) / piece, 0.0, 1.0) : 1.0;
    out[j] = line[i - 1] + t * (line[i] - line[i - 1]);
  }
  out.front() = line.front();
  out.back() = line.back();
  return out;
}

Result<std::vector<Vec2>> boundaryStations(const Stroke& s, const char* name) {
  const std::vector<Vec2> line = polylineOf(s.path, 16);
  for (const Vec2& p : line)
    if (!finite(p)) return refuse(std::string(name) + " has a point that is not a number");
  double length = 0;
  if (line.size() < 2) return refuse(std::string(name) + " has no length: draw it along the flow");
  std::vector<Vec2> out = stationsAlong(line, GasPath::kStations, length);
  if (!(length > 1e-9)) return refuse(std::string(name) + " has no length: draw it along the flow");
  return out;
}

/// Seconds to travel `px` while the speed factor goes linearly from r0 to r1 (speed 1 px/s):
/// the integral of dx / r(x), exact for a linear r, so a straight acceleration ramp times as
/// its analytic integral does.
double secondsAcross(double px, double r0, double r1) {
  const double d = r1 - r0;
  if (std::abs(d) < 1e-9 * r0) return px * 2 / (r0 + r1);
  return px * std::log1p(d / r0) / d;
}

double lerp(double a, double b, double t) { return a + t * (b - a); }

}  // namespace

Result<GasPath> GasPath::make(const Stroke& a, const Stroke& b, const Stroke* acceleration, const GasSpec& spec) {
  auto sa = boundaryStations(a, "Boundary A");
  if (!sa) return sa.refusal();
  auto sb = boundaryStations(b, "Boundary B");
  if (!sb) return sb.refusal();
  GasPath path;
  path.a_ = std::move(sa).value();
  path.b_ = std::move(sb).value();
  // Drawn against A's direction, B is read backwards: A's first point is where the flow starts.
  const auto& A = path.a_;
  auto& B = path.b_;
  if (glm::length(A.front() - B.back()) + glm::length(A.back() - B.front()) <
      glm::length(A.front() - B.front()) + glm::length(A.back() - B.back()))
    std::reverse(B.begin(), B.end());

  path.depthScale_ = std::isfinite(spec.depthScale) ? spec.depthScale : 1.0;
  path.speed_ = (std::isfinite(spec.speed) && spec.speed > 0) ? spec.speed : 0.0;
  path.speedShare_ = speedFactorsAlong(acceleration, spec.accelerationHeight, kStations);
  path.halfWidth_.resize(kStations);
  path.time_.assign(kStations, 0.0);
  path.stationPx_.assign(kLast, 0.0);
  for (std::size_t j = 0; j < kStations; ++j) path.halfWidth_[j] = glm::length(B[j] - A[j]) / 2;
  for (std::size_t j = 0; j < kLast; ++j) {
    const double px = glm::length((A[j + 1] + B[j + 1]) - (A[j] + B[j])) / 2;
    path.length_ += px;
    path.stationPx_[j] = px;
    const double dt = secondsAcross(px, path.speedShare_[j], path.speedShare_[j + 1]);
    path.time_[j + 1] = path.time_[j] + (path.speed_ > 0 ? dt / path.speed_ : 0.0);
  }
  if (!(path.length_ > 1e-9) || !std::isfinite(path.length_))
    return refuse("the path has no length: its boundaries must run along the flow");
  return path;
}

GasPathPoint GasPath::at(double s, double u, double depth) const {
  GasPathPoint out;
  if (a_.empty()) return out;
  s = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  u = std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.5;
  depth = std::isfinite(depth) ? std::clamp(depth, -1.0, 1.0) : 0.0;
  const double x = s * double(kLast);
  const std::size_t j = std::min(std::size_t(x), kLast - 1);
  const double t = x - double(j);
  const double bulge = depth * depthScale_ * std::sqrt(std::max(0.0, 1 - (2 * u - 1) * (2 * u - 1)));
  const Vec2 p0 = a_[j] + u * (b_[j] - a_[j]), p1 = a_[j + 1] + u * (b_[j + 1] - a_[j + 1]);
  const double z0 = bulge * halfWidth_[j], z1 = bulge * halfWidth_[j + 1];
  const Vec2 p = p0 + t * (p1 - p0);
  out.position = {p.x, p.y, lerp(z0, z1, t)};
  const double per = double(kLast);  // stations per unit s
  out.direction = {(p1.x - p0.x) * per, (p1.y - p0.y) * per, (z1 - z0) * per};
  return out;
}

double GasPath::speedFactorAt(double s) const {
  if (speedShare_.empty()) return 1.0;
  s = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  const double x = s * double(kLast);
  const std::size_t j = std::min(std::size_t(x), kLast - 1);
  return lerp(speedShare_[j], speedShare_[j + 1], x - double(j));
}

double GasPath::pace(double s, double speedFactor) const {
  if (a_.empty() || !(speed_ > 0) || !(speedFactor > 0) || !std::isfinite(speedFactor)) return 0.0;
  s = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  const std::size_t j = std::min(std::size_t(s * double(kLast)), kLast - 1);
  const double px = stationPx_[j];
  if (!(px > 0)) return 0.0;
  // The middle line advances speed * r * f px/s, one station (1 / kLast of s) per px of station.
  return speed_ * speedFactorAt(s) * speedFactor / (px * double(kLast));
}

GasPoint3 GasPath::velocityAt(double s, double u, double depth, double speedFactor) const {
  const double k = pace(s, speedFactor);
  const GasPoint3 d = at(s, u, depth).direction;  // per unit s
  return {d.x * k, d.y * k, d.z * k};
}

double GasPath::distanceAfter(double seconds, double speedFactor) const {
  if (time_.empty() || !(speed_ > 0) || !(speedFactor > 0) || !std::isfinite(speedFactor)) return 0.0;
  if (!(seconds > 0)) return 0.0;
  const double T = seconds * speedFactor;  // seconds at factor 1
  if (T >= time_.back()) return 1.0;
  // The last station reached by T: a branch-free halving over the 64 stations (a frame asks
  // this for every particle, and a branching search mispredicts half its steps).
  const double* at = time_.data();
  for (std::size_t n = kStations; n > 1;) {
    const std::size_t half = n / 2;
    at = at[half] <= T ? at + half : at;
    n -= half;
  }
  const std::size_t j = std::min(std::size_t(at - time_.data()), kLast - 1);
  const double px = stationPx_[j];
  const double r0 = speedShare_[j], r1 = speedShare_[j + 1], d = r1 - r0;
  const double k = (T - time_[j]) * speed_ / px;  // px travelled at r = 1, in station lengths
  const double x = std::abs(d) < 1e-9 * r0 ? k * r0 : r0 * std::expm1(k * d) / d;
  return (double(j) + std::clamp(x, 0.0, 1.0)) / double(kLast);
}

double GasPath::travelSeconds(double speedFactor) const {
  if (time_.empty() || !(speed_ > 0) || !(speedFactor > 0) || !std::isfinite(speedFactor))
    return std::numeric_limits<double>::infinity();
  return time_.back() / speedFactor;
}

}  // namespace ink
