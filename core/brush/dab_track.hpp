#pragma once
// The dab track of a stroke: its fitted path measured in "dab index" u(s) = integral of
// ds / (spacing x diameter(s)) and in arc length s, tabulated at fixed parameters of every
// segment so both are continuous functions of the control points. Dab k sits where u = k;
// an airbrush flow dab sits at a fraction of s. Lookups interpolate the parameter between the
// tabulated knots (monotone cubic Hermite on the known slopes), so they are continuous too.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/stroke/stroke_path.hpp"

namespace ink::dab {

/// Tabulated knots per segment (plus one): enough that the Hermite lookup follows a fitted
/// cubic's speed to well under a percent of a spacing.
inline constexpr int kKnotsPerSegment = 8;
/// Diameters below this (scene px) count as this for spacing: a zero-width point must not
/// ask for infinitely many dabs.
inline constexpr double kMinSpacingDiameter = 0.1;

struct Knot {
  std::uint32_t segment = 0;
  double t = 0;        // parameter in the segment
  double u = 0, s = 0; // dab index and arc length from the stroke's start
  double du = 0, ds = 0;  // their derivatives with respect to t
};

/// Where along the path: segment and parameter.
struct Place {
  std::uint32_t segment = 0;
  double t = 0;
};

class Track {
 public:
  /// Measures `path` (at least one segment, sizes and values already checked finite) for dabs
  /// every `spacing` diameters. False if a total is not finite (absurd coordinates).
  bool build(const StrokePath& path, double spacing);
  double totalU() const { return knots_.empty() ? 0 : knots_.back().u; }
  double totalS() const { return knots_.empty() ? 0 : knots_.back().s; }

  /// Lookups for ascending targets: each resumes from the last knot it used.
  Place atU(double u) { return find(u, &Knot::u, &Knot::du); }
  Place atS(double s) { return find(s, &Knot::s, &Knot::ds); }
  void rewind() { cursor_ = 0; }

 private:
  Place find(double v, double Knot::*value, double Knot::*slope);
  std::vector<Knot> knots_;
  std::size_t cursor_ = 0;
};

}  // namespace ink::dab
