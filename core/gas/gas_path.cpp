#include "core/gas/gas_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/gas/acceleration_curve.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink {
namespace {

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

}  // namespace ink
