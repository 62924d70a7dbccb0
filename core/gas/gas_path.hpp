#pragma once
// A phenomenon's animation path at one frame (dissertation 9.3.1): the two boundary strokes of
// its in-between resampled by arc length into stations, the acceleration curve read as a speed
// profile along the path and integrated once into time-to-distance, and the inflation of the
// flat region between the boundaries into a Teddy-like volume (docs/gas.md, "Inflation"):
// a particle's path lies a fraction u across from A to B and a depth d (-1..1) off the drawing
// plane, at z = d * depthScale * halfWidth(s) * sqrt(1 - (2u - 1)^2): an elliptic cross-section
// whose depth is the local half width, so wide areas are fat and narrow ones thin.
// Model px, the drawing's axes (x right, y down), z toward the viewer.
#include <cstddef>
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

}  // namespace ink
