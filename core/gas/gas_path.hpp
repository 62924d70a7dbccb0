#pragma once
// A phenomenon's animation path at one frame (dissertation 9.3.1): the two boundary strokes of
// its in-between resampled by arc length into stations, the acceleration curve read as a speed
// profile along the path and integrated once into time-to-distance, and the inflation of the
// flat region between the boundaries into a Teddy-like volume (docs/gas.md, "Inflation"):
// a particle's path lies a fraction u across from A to B and a depth d (-1..1) off the drawing
// plane, at z = d * depthScale * halfWidth(s) * sqrt(1 - (2u - 1)^2): an elliptic cross-section
// whose depth is the local half width, so wide areas are fat and narrow ones thin.
// Model px, the drawing's axes (x right, y down), z toward the viewer.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/geom/vec2.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

struct GasSpec;

struct GasPoint3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const GasPoint3&) const = default;
};

/// Where a particle is on its path and which way it travels (not normalised; zero only on a
/// degenerate path).
struct GasPathPoint {
  GasPoint3 position;
  GasPoint3 direction;
};

class GasPath {
 public:
  /// Stations along the path (both boundaries at the same arc-length fractions).
  static constexpr std::size_t kStations = 64;
  static constexpr std::size_t kLast = kStations - 1;  // the last station's index

  /// The path between boundaries `a` and `b` (their fitted curves; the direction of travel is
  /// from each one's first point to its last), its speed profile from `acceleration` (null or
  /// empty: constant speed). Refused, with why, when a boundary has no length.
  static Result<GasPath> make(const Stroke& a, const Stroke& b, const Stroke* acceleration, const GasSpec& spec);

  /// The point at distance fraction s (0..1) of a particle's path `u` across, `depth` off the
  /// plane.
  GasPathPoint at(double s, double u, double depth) const;
  /// The distance fraction (0..1) reached `seconds` after entering the path at `speedFactor`
  /// times the spec's speed; >= 1 once the path is travelled.
  double distanceAfter(double seconds, double speedFactor) const;
  /// Seconds to travel the whole path at `speedFactor` times the spec's speed.
  double travelSeconds(double speedFactor) const;
  /// The path's middle line length, model px.
  double length() const { return length_; }
  /// The acceleration curve's speed factor r(s) at distance fraction s (docs/gas.md,
  /// "Acceleration curve"): 1 without a curve, never below 0.05.
  double speedFactorAt(double s) const;
  /// Velocity, model px per second, of a particle `u` across and `depth` off the plane at
  /// distance fraction s travelling at `speedFactor` times the spec's speed: the path's
  /// tangent scaled by how fast s advances (speed is measured along the middle line).
  GasPoint3 velocityAt(double s, double u, double depth, double speedFactor) const;
  /// How fast the distance fraction advances at s, per second, at `speedFactor`: a point's
  /// velocity is its `at(...).direction` times this.
  double pace(double s, double speedFactor) const;

  /// Where distance fraction s falls among the stations: the station before it and how far on
  /// to the next (0..1). A particle's position and pace share it (found once, not twice).
  struct Station {
    std::size_t j = 0;
    double t = 0;
  };
  static Station stationOf(double s);
  /// at(s, u, depth) and pace(s, speedFactor) with s's station found once (the same numbers).
  GasPathPoint at(Station station, double u, double depth) const;
  double pace(Station station, double speedFactor) const;

 private:
  std::vector<Vec2> a_, b_;           // kStations points each
  std::vector<double> halfWidth_;     // per station
  std::vector<double> time_;          // seconds to reach each station at speed factor 1
  std::vector<double> speedShare_;    // r(s) per station (the acceleration curve)
  std::vector<double> stationPx_;     // middle line length from each station to the next
  double length_ = 0;
  double depthScale_ = 1;
  double speed_ = 0;                  // the spec's speed, px / s (0: the particles stay put)
};

// The lookups a frame makes for every particle, inline so that the particles' loop makes no
// call for them (the same arithmetic, so the same bits).

inline GasPath::Station GasPath::stationOf(double s) {
  s = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  const double x = s * double(kLast);
  const std::size_t j = std::min(std::size_t(x), kLast - 1);
  return {j, x - double(j)};
}

inline GasPathPoint GasPath::at(double s, double u, double depth) const { return at(stationOf(s), u, depth); }

inline GasPathPoint GasPath::at(Station station, double u, double depth) const {
  GasPathPoint out;
  if (a_.empty()) return out;
  u = std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.5;
  depth = std::isfinite(depth) ? std::clamp(depth, -1.0, 1.0) : 0.0;
  const std::size_t j = station.j;
  const double t = station.t;
  const double bulge = depth * depthScale_ * std::sqrt(std::max(0.0, 1 - (2 * u - 1) * (2 * u - 1)));
  const Vec2 p0 = a_[j] + u * (b_[j] - a_[j]), p1 = a_[j + 1] + u * (b_[j + 1] - a_[j + 1]);
  const double z0 = bulge * halfWidth_[j], z1 = bulge * halfWidth_[j + 1];
  const Vec2 p = p0 + t * (p1 - p0);
  out.position = {p.x, p.y, z0 + t * (z1 - z0)};
  const double per = double(kLast);  // stations per unit s
  out.direction = {(p1.x - p0.x) * per, (p1.y - p0.y) * per, (z1 - z0) * per};
  return out;
}

inline double GasPath::speedFactorAt(double s) const {
  if (speedShare_.empty()) return 1.0;
  const Station at = stationOf(s);
  return speedShare_[at.j] + at.t * (speedShare_[at.j + 1] - speedShare_[at.j]);
}

inline double GasPath::pace(double s, double speedFactor) const { return pace(stationOf(s), speedFactor); }

inline double GasPath::pace(Station station, double speedFactor) const {
  if (a_.empty() || !(speed_ > 0) || !(speedFactor > 0) || !std::isfinite(speedFactor)) return 0.0;
  const std::size_t j = station.j;
  const double px = stationPx_[j];
  if (!(px > 0)) return 0.0;
  // r(s), as speedFactorAt gives it, at the station already found.
  const double r = speedShare_.empty() ? 1.0 : speedShare_[j] + station.t * (speedShare_[j + 1] - speedShare_[j]);
  // The middle line advances speed * r * f px/s, one station (1 / kLast of s) per px of station.
  return speed_ * r * speedFactor / (px * double(kLast));
}

inline GasPoint3 GasPath::velocityAt(double s, double u, double depth, double speedFactor) const {
  const double k = pace(s, speedFactor);
  const GasPoint3 d = at(s, u, depth).direction;  // per unit s
  return {d.x * k, d.y * k, d.z * k};
}

inline double GasPath::distanceAfter(double seconds, double speedFactor) const {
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

inline double GasPath::travelSeconds(double speedFactor) const {
  if (time_.empty() || !(speed_ > 0) || !(speedFactor > 0) || !std::isfinite(speedFactor))
    return std::numeric_limits<double>::infinity();
  return time_.back() / speedFactor;
}

}  // namespace ink
